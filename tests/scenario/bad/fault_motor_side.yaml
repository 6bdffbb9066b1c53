# expect: 6: faults[0].motor.side must be 'left' or 'right', not the string 'lft'
track:
  closed: false
  path: [{straight: 2.0}]
faults:
  - motor: {side: lft, gain: 0.8}
