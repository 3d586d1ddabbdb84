# expect: links[0].limits: expected a finite number
# .inf is a number, so limits are two numbers; the finite rule names limits itself (the
# document reports at an entry only for matrices)
name: unbounded
links:
  - {joint: prismatic, limits: [0, .inf]}
