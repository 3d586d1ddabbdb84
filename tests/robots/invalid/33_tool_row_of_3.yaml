# expect: tool: expected 4 rows of 4 numbers
name: narrow_tool
links:
  - {joint: revolute}
tool:
  - [1, 0, 0, 0]
  - [0, 1, 0]
  - [0, 0, 1, 0.1]
  - [0, 0, 0, 1]
