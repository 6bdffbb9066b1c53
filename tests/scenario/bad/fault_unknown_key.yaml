# expect: 6: unknown key `frm` in faults[0]; did you mean `from`?
track:
  closed: false
  path: [{straight: 2.0}]
faults:
  - frm: 3
    encoder: {side: left, dead: true}
