# expect: 6: `offset` goes with `at`
track:
  closed: false
  path: [{straight: 2.0}]
obstacles:
  - circle: {center: [1.0, 0.5], offset: 0.2, radius: 0.1}
