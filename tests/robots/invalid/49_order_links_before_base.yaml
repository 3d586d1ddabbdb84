# expect: links[0].limits: missing
base: [1, 2]
name: order_base
links:
  - {joint: prismatic}
