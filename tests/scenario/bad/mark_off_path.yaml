# expect: 6: mark at s = 3 is off the path
track:
  closed: false
  path: [{straight: 2.0}]
  marks:
    - {at: 3.0}
