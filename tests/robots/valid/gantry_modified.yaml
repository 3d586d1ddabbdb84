# A Cartesian gantry in modified DH: three prismatic joints, one with an offset that moves its
# range across zero, which is what the reach takes the largest |d| of.
name: gantry
convention: modified
length_unit: m
links:
  - {joint: prismatic, limits: [0, 2]}
  - {joint: prismatic, alpha: -1.5707963267948966, theta: 1.5707963267948966, limits: [-0.5, 1.5]}
  - {joint: prismatic, a: -0.25, alpha: 1.5707963267948966, offset: -1, limits: [0.25, 1.5]}
