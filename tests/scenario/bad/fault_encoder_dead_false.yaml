# expect: 6: `dead` of an encoder can only be `true`
track:
  closed: false
  path: [{straight: 2.0}]
faults:
  - encoder: {side: left, dead: false}
