# expect: 6: an obstacle needs exactly one shape
track:
  closed: false
  path: [{straight: 2.0}]
obstacles:
  - {}
