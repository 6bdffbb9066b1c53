# expect: 6: faults[0].encoder.missed must be <= 1 (got 2)
track:
  closed: false
  path: [{straight: 2.0}]
faults:
  - encoder: {side: right, missed: 2}
