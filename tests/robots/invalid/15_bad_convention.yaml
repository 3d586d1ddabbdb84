# expect: convention: expected one of standard, modified
name: craig
convention: craig
links:
  - {joint: revolute}
