# expect: base: expected 4 rows of 4 numbers
name: named_base
links:
  - {joint: revolute}
base: identity
