# expect: name: missing
links:
  - {joint: revolute}
