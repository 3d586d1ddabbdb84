# expect-prefix: (top): not valid YAML:
# YAML requires the keys of a mapping to be distinct; parsers that accept this disagree on
# which a wins
name: twice
links:
  - {joint: revolute, a: 0.1, a: 0.2}
