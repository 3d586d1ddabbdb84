# expect: name: expected letters, digits, '_' or '-'
name: my robot
links:
  - {joint: revolute}
