# expect: links[0].limits: lower > upper
name: reversed
links:
  - {joint: revolute, limits: [1, -1]}
