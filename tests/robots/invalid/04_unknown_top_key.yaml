# expect: colour: unknown key
name: painted
colour: red
links:
  - {joint: revolute}
