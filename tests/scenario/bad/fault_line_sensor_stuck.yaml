# expect: 6: faults[0].line_sensor.stuck must be 0 or 1, not 2
track:
  closed: false
  path: [{straight: 2.0}]
faults:
  - line_sensor: {index: 1, stuck: 2}
