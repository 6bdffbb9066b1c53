# expect: 1: file is empty
# (only comments)
