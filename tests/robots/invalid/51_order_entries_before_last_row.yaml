# expect: tool[2][0]: expected a number
# the last row is wrong too, but all entries are read (row by row) before rows are judged
name: order_entries
links:
  - {joint: revolute}
tool:
  - [1, 0, 0, 0]
  - [0, 1, 0, 0]
  - [zero, 0, 1, 0]
  - [0, 0, 1, 1]
