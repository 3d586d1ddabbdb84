# expect: links[0].mass: unknown key
# the link has a bad number first in the file and no joint; its unknown keys are found first
name: order_link
links:
  - {a: none, mass: 1}
