# expect: 7: unknown key `lap` in challenge.goal[0]; did you mean `laps`?
track:
  closed: false
  path: [{straight: 2.0}]
challenge:
  goal:
    - lap: 2
