# expect: name: expected a string
name: 560
links:
  - {joint: revolute}
