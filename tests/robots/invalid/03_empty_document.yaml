# expect: (top): expected a mapping
# a file of comments only is an empty document: there is no mapping in it
