# The longest chain allowed.
name: snake8
links:
  - {joint: revolute, a: 0.1}
  - {joint: revolute, a: 0.1}
  - {joint: revolute, a: 0.1}
  - {joint: revolute, a: 0.1}
  - {joint: revolute, a: 0.1}
  - {joint: revolute, a: 0.1}
  - {joint: revolute, a: 0.1}
  - {joint: prismatic, limits: [-0.2, 0.1]}
