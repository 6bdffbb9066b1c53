# expect: 7: overlaps the gap at s = 0.2
track:
  closed: false
  path: [{straight: 2.0}]
  gaps:
    - {at: 0.2, length: 0.3}
    - {at: 0.4, length: 0.3}
