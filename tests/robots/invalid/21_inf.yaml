# expect: links[0].offset: expected a finite number
name: inf_offset
links:
  - {joint: revolute, offset: -.inf}
