# expect: (top): not valid YAML: more than one document
name: a
links: [{joint: revolute}]
---
name: b
