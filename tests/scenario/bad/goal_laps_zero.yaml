# expect: 7: challenge.goal[0].laps must be >= 1 (got 0)
track:
  closed: false
  path: [{straight: 2.0}]
challenge:
  goal:
    - laps: 0
