# expect: 3: track.start.x must be a finite number, not inf
track:
  start: {x: .inf, y: 0, heading: 0}
  path: [{straight: 1}]
  closed: false
