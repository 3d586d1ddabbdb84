# expect: links[0].~: unknown key
# ~ is YAML's null; as a key it is still only the text ~, which no rule knows
name: nullkey
links: [{joint: revolute, ~: 1}]
