# expect: angle_unit: expected one of rad, deg
name: gradians
angle_unit: grad
links:
  - {joint: revolute}
