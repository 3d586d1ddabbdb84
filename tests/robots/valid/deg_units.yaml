# angle_unit deg converts alpha, theta, and a revolute joint's offset and limits - not lengths,
# not a prismatic joint's offset or limits. The numbers use several YAML 1.2 forms.
name: deg-units_2
angle_unit: deg
length_unit: mm
links:
  - {joint: revolute,  a: 1e-3, alpha: 90,  d: -0.5, offset: 30, limits: [-90, 45]}
  - {joint: prismatic, a: .5,   alpha: -45, theta: 180, offset: 3, limits: [+2, 10]}
  - {joint: revolute,  alpha: 1.5e1}
