# The 5-DOF spherical manipulator of seed 002 (its Table 1, standard DH, millimetres): two
# revolute base joints, a prismatic joint, two revolute wrist joints. Limits: the seed's test
# ranges (theta1, theta4, theta5 in [-90, 90] deg, theta2 in [-35, 20] deg, d3 in [160, 760] mm).
name: sanchez5
convention: standard
angle_unit: deg
length_unit: mm
links:
  - {joint: revolute,  a: 0, alpha:  90, d: 106,              limits: [-90, 90]}
  - {joint: revolute,  a: 0, alpha: -90, d: 130, offset: 90,  limits: [-35, 20]}
  - {joint: prismatic, a: 0, alpha:   0, theta: 0,            limits: [160, 760]}
  - {joint: revolute,  a: 0, alpha:  90, d: 0,                limits: [-90, 90]}
  - {joint: revolute,  a: 0, alpha:   0, d: 0,                limits: [-90, 90]}
