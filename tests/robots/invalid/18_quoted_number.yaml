# expect: links[0].d: expected a number
# a quoted scalar is a string in YAML, whatever its text
name: quoted
links:
  - {joint: revolute, d: "0.5"}
