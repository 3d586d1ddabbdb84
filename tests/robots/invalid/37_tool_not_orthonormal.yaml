# expect: tool: rotation part is not orthonormal with determinant +1
# scaled by 2: determinant 8 and columns of length 2
name: scaled_tool
links:
  - {joint: revolute}
tool:
  - [2, 0, 0, 0]
  - [0, 2, 0, 0]
  - [0, 0, 2, 0]
  - [0, 0, 0, 1]
