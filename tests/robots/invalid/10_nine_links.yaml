# expect: links: expected a list of 1 to 8 links
name: nine
links:
  - {joint: revolute}
  - {joint: revolute}
  - {joint: revolute}
  - {joint: revolute}
  - {joint: revolute}
  - {joint: revolute}
  - {joint: revolute}
  - {joint: revolute}
  - {joint: revolute}
