# expect: 6: either as `at` or as `x`, `y`, `heading`, not both
track:
  closed: false
  path: [{straight: 2.0}]
robot:
  start: {at: 0.5, x: 0.5, y: 0.0, heading: 0}
