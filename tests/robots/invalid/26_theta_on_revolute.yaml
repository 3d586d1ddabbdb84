# expect: links[0].theta: not allowed for a revolute joint (theta = q + offset)
name: fixed_hinge
links:
  - {joint: revolute, theta: 0.5}
