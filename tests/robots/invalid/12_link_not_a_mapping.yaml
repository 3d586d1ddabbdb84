# expect: links[1]: expected a mapping
name: bare
links:
  - {joint: revolute}
  - revolute
