# expect: 6: unknown key `wheel_bse` in robot; did you mean `wheel_base`?
track:
  closed: false
  path: [{straight: 2.0}]
robot:
  wheel_bse: 0.2
