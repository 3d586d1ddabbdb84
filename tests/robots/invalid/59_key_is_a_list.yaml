# expect: [a, b]: unknown key
# a collection as a key is shown in flow style
name: listkey
links: [{joint: revolute}]
? [a, b]
: 1
