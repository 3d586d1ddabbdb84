name: two_links
links:
  - {joint: revolute, a: 0.5, alpha: 90}
  - {joint: prismatic, theta: 0, limits: [0, 0.2]}
angle_unit: deg
