# expect: 6: faults[0].wheel.slip must be < 1 (got 1.5)
track:
  closed: false
  path: [{straight: 2.0}]
faults:
  - wheel: {side: left, slip: 1.5}
