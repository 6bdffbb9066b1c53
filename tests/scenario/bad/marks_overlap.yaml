# expect: 7: overlaps the mark at s = 1
track:
  closed: false
  path: [{straight: 2.0}]
  marks:
    - {at: 1.0}
    - {at: 1.01}
