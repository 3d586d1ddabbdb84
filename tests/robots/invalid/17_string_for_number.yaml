# expect: links[0].a: expected a number
name: wordy
links:
  - {joint: revolute, a: long}
