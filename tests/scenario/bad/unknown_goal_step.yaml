# expect: 8: unknown goal step `turn_arround`; did you mean `turn_around`?
track:
  closed: false
  path: [{straight: 2.0}]
challenge:
  goal:
    - laps: 1
    - turn_arround
