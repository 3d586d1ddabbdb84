# expect: links[1].mass: unknown key
name: heavy
links:
  - {joint: revolute}
  - {joint: revolute, a: 0.1, mass: 2.5}
