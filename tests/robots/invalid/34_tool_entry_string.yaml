# expect: tool[1][3]: expected a number
name: worded_tool
links:
  - {joint: revolute}
tool:
  - [1, 0, 0, 0]
  - [0, 1, 0, ten]
  - [0, 0, 1, 0.1]
  - [0, 0, 0, 1]
