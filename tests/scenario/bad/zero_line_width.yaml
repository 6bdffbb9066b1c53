# expect: 3: track.line_width must be > 0
track:
  line_width: 0
  path: [{straight: 1}]
  closed: false
