# expect: 6: faults[0]: `until` (10 s) must be after `from` (20 s)
track:
  closed: false
  path: [{straight: 2.0}]
faults:
  - {from: 20, until: 10, encoder: {side: left, dead: true}}
