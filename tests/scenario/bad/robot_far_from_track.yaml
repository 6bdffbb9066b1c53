# expect: 6: the robot starts 0.50 m from the track's centre line
track:
  closed: false
  path: [{straight: 2.0}]
robot:
  start: {x: 1.0, y: 0.5, heading: 0}
