# expect: (top): nested deeper than 32 levels at line 5, column 38
# deeper than any robot file needs: refused before a node is built, with the place
name: deep
links: [{joint: revolute}]
base: [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]
