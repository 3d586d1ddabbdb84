# expect: base[2][3]: expected a finite number
name: nan_base
links:
  - {joint: revolute}
base:
  - [1, 0, 0, 0]
  - [0, 1, 0, 0]
  - [0, 0, 1, .NaN]
  - [0, 0, 0, 1]
