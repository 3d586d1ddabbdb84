# expect: links[0].limits: expected [lower, upper]
name: worded_limits
links:
  - {joint: prismatic, limits: [0, "1"]}
