# expect: 6: obstacles[0].box.size[1] must be > 0 (got -0.2)
track:
  closed: false
  path: [{straight: 2.0}]
obstacles:
  - box: {at: 1.0, size: [0.2, -0.2]}
