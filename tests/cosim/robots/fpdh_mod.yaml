# For the cosimulation of the floating-point DH chain: modified (Craig) DH, a half-turn twist
# (two quarter turns, exact sign flips), revolute joints with and without offsets, a tool.
name: fpdh_mod
convention: modified
length_unit: m
links:
  - {joint: revolute, d: 0.3, limits: [-3, 3]}
  - {joint: revolute, a: 0.25, alpha: 3.141592653589793, offset: -0.7, limits: [-2.5, 2.5]}
  - {joint: revolute, a: 0.2, alpha: 0.9, d: -0.05, limits: [-3, 3]}
tool:
  - [1, 0, 0, 0]
  - [0, 1, 0, 0]
  - [0, 0, 1, 0.12]
  - [0, 0, 0, 1]
