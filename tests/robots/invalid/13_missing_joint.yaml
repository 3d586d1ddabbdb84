# expect: links[0].joint: missing
name: jointless
links:
  - {a: 0.1, d: 0.2}
