# expect: 6: a mark along the path
track:
  closed: false
  path: [{straight: 2.0}]
  marks:
    - {at: 1.0, angle: 180}
