# expect: colour: unknown key
# name is missing too, but unknown top-level keys are looked for first (order step 2 before 3)
links: []
colour: red
