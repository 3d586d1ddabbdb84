# expect: links[0].limits: expected [lower, upper]
name: three_limits
links:
  - {joint: revolute, limits: [-1, 0, 1]}
