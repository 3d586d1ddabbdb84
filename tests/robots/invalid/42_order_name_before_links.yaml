# expect: name: missing
# links and convention are wrong too; name comes first in step 3, wherever it is in the file
links: []
convention: sideways
