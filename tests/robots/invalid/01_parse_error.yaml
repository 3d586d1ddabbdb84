# expect-prefix: (top): not valid YAML:
name: [unclosed
links:
  - {joint: revolute}
