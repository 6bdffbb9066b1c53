# expect: 2: the top level must be a mapping
- straight: 1
- straight: 2
