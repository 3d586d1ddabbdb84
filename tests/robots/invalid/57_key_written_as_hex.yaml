# expect: 0x10: unknown key
# A key is shown as the file writes it: 0x10, not the integer 16 that YAML 1.2 would read there
name: hexkey
links: [{joint: revolute}]
0x10: 1
