# expect: 6: exactly one of `at` (along the path) or `center`
track:
  closed: false
  path: [{straight: 2.0}]
obstacles:
  - box: {at: 1.0, center: [1.0, 0.0], size: [0.2, 0.2]}
