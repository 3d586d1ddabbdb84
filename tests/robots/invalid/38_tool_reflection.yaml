# expect: tool: rotation part is not orthonormal with determinant +1
# a mirror: orthonormal, determinant -1
name: mirrored_tool
links:
  - {joint: revolute}
tool:
  - [1, 0, 0, 0]
  - [0, 1, 0, 0]
  - [0, 0, -1, 0]
  - [0, 0, 0, 1]
