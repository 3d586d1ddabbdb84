# expect: con\x09trol\x1bkey: unknown key
name: ctl
links: [{joint: revolute}]
"con\ttrol\ekey": 1
