# expect-prefix: (top): not valid YAML:
# an unknown key, a missing name and a syntax error: the document is judged first
colour: red
links: [{joint: revolute}
