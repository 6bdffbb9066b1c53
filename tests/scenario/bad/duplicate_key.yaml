# expect: 5: duplicate key `path` (first given at line 3)
track:
  path: [{straight: 1}]
  closed: false
  path: [{straight: 2}]
