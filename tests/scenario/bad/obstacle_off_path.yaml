# expect: 6: obstacle at s = 2.5 is off the path
track:
  closed: false
  path: [{straight: 2.0}]
obstacles:
  - box: {at: 2.5, size: [0.2, 0.2]}
