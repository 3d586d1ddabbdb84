# expect: links[0].alpha: expected a number
name: truthy
links:
  - {joint: revolute, alpha: true}
