# expect: links: expected a list of 1 to 8 links
name: mapped
links:
  first: {joint: revolute}
