# expect: 7: obstacle is outside the world
track:
  closed: false
  path: [{straight: 2.0}]
obstacles:
  - box: {at: 1.0, size: [0.2, 0.2]}
  - circle: {center: [50.0, 0.0], radius: 0.1}
