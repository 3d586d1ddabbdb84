# expect: links[0].limits: missing
name: endless
links:
  - {joint: prismatic}
