# expect: 6: needs `at` (s along the path) or all of `x`, `y`, `heading`
track:
  closed: false
  path: [{straight: 2.0}]
robot:
  start: {x: 1.0, y: 0.0}
