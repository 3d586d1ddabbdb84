# expect: base: last row must be 0 0 0 1
name: projective
links:
  - {joint: revolute}
base:
  - [1, 0, 0, 0]
  - [0, 1, 0, 0]
  - [0, 0, 1, 0]
  - [0, 0, 0.001, 1]
