# expect: links: missing
name: nothing
