# expect: 6: (got `box`, `circle`)
track:
  closed: false
  path: [{straight: 2.0}]
obstacles:
  - box: {at: 1.0, size: [0.2, 0.2]}
    circle: {at: 1.5, radius: 0.1}
