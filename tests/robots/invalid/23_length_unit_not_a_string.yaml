# expect: length_unit: expected a string
name: listed_unit
length_unit: [m]
links:
  - {joint: revolute}
