# expect: links[0].<<: unknown key
# YAML 1.1's merge key is not YAML 1.2: here it is a key like any other, and not a known one
name: merged
links: [{<<: {joint: revolute}}]
