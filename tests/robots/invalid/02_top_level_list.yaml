# expect: (top): expected a mapping
- name: listed
- links: []
