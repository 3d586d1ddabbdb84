# expect-prefix: (top): not valid YAML:
name: a
links: [{joint: revolute}]
---
name: b
