# expect: base: rotation part is not orthonormal with determinant +1
tool: [1]
name: order_matrices
links:
  - {joint: revolute}
base:
  - [0, 1, 0, 0]
  - [1, 0, 0, 0]
  - [0, 0, 1, 0]
  - [0, 0, 0, 1]
