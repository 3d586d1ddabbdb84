# expect: links[1].alpha: expected a number
# link 1 is read completely before link 2 is looked at, so its value error wins over link 2's
# unknown key
name: order_links
links:
  - {joint: revolute}
  - {joint: revolute, alpha: steep}
  - {joint: revolute, mass: 3}
