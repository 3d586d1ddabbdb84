# expect: links[0].joint: expected one of revolute, prismatic
name: spherical
links:
  - {joint: spherical}
