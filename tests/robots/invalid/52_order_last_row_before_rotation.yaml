# expect: tool: last row must be 0 0 0 1
name: order_rows
links:
  - {joint: revolute}
tool:
  - [3, 0, 0, 0]
  - [0, 3, 0, 0]
  - [0, 0, 3, 0]
  - [0, 0, 0, 2]
