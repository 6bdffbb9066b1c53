# expect: 5: noise.motor must be >= 0 (got -0.1)
track:
  closed: false
  path: [{straight: 2.0}]
noise: {motor: -0.1}
