# expect: 6: polygon has no area
track:
  closed: false
  path: [{straight: 2.0}]
obstacles:
  - polygon: {points: [[0, 1], [1, 1], [2, 1]]}
