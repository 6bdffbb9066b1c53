# expect: 6: challenge.time_limit must be > 0
track:
  closed: false
  path: [{straight: 2.0}]
challenge:
  time_limit: -5
