# expect: links[0].joint: expected one of revolute, prismatic
name: order_joint
links:
  - {theta: 1, d: 1, joint: helical}
