# expect: 6: polygon is not simple
track:
  closed: false
  path: [{straight: 2.0}]
obstacles:
  - polygon: {points: [[0.5, 0.5], [1.0, 1.0], [1.0, 0.5], [0.5, 1.0]]}
