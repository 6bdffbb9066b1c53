# expect: 6: runs off the path
track:
  closed: false
  path: [{straight: 1.0}]
  gaps:
    - {at: 0.9, length: 0.25}
