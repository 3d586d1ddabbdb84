# expect: links[0].d: expected a finite number
name: nan_d
links:
  - {joint: revolute, d: .nan}
