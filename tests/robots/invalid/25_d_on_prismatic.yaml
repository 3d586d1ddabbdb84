# expect: links[1].d: not allowed for a prismatic joint (d = q + offset)
name: fixed_slider
links:
  - {joint: revolute}
  - {joint: prismatic, d: 0.2, limits: [0, 1]}
