# expect: 6: `stop_at_start` must be the last goal step
track:
  closed: false
  path: [{straight: 2.0}]
challenge:
  goal: [stop_at_start, {laps: 1}]
