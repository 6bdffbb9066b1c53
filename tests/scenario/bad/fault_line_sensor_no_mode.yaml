# expect: 6: a line_sensor fault needs exactly one of `stuck` or `flip_rate`
track:
  closed: false
  path: [{straight: 2.0}]
faults:
  - line_sensor: {index: 1}
