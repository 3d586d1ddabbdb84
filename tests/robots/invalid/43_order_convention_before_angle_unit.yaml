# expect: convention: expected one of standard, modified
angle_unit: turns
convention: Standard
name: capital
links:
  - {joint: revolute}
