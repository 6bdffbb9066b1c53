# expect: 8: the robot starts inside obstacle 1
track:
  closed: false
  path: [{straight: 2.0}]
obstacles:
  - box: {at: 0.2, size: [0.2, 0.2]}
robot:
  start: {at: 0.15}
