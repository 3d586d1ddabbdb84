# expect: links[0].d: not allowed for a prismatic joint (d = q + offset)
# a is not a number and comes first in the file, but not-allowed keys are looked for before
# any value is read
name: order_prismatic
links:
  - {a: wide, joint: prismatic, d: 1, limits: [0, 1]}
