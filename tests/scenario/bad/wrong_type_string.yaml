# expect: 3: track.line_width must be a number, not the string 'wide'
track:
  line_width: wide
  path: [{straight: 1}]
  closed: false
