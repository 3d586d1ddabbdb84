# expect: links[0].a: expected a number
# values are read in the order a, alpha, d, theta, offset, limits whatever the file's order
name: order_values
links:
  - {limits: [1, 0], offset: x, alpha: y, joint: revolute, a: z}
