# expect: 6: a fault needs exactly one of `line_sensor`, `ranger`, `motor`, `wheel` or `encoder` (got `line_sensor`, `motor`)
track:
  closed: false
  path: [{straight: 2.0}]
faults:
  - line_sensor: {index: 1, stuck: 0}
    motor: {side: left, gain: 0.5}
