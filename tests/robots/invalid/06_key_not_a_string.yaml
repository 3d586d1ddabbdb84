# expect: 3: unknown key
name: numbered
links:
  - {joint: revolute}
3: three
