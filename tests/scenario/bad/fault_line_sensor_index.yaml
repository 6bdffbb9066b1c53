# expect: 6: faults[0].line_sensor.index must be <= 4 (got 5)
track:
  closed: false
  path: [{straight: 2.0}]
faults:
  - line_sensor: {index: 5, stuck: 0}
