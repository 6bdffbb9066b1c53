# expect: 5: noise: must be `off` (or false), `on` (or true), or a mapping
track:
  closed: false
  path: [{straight: 2.0}]
noise: loud
