# expect: 6: `stuck` of a ranger must be `max`, `min` or whole cm (e.g. 30), not the string 'maximum'
track:
  closed: false
  path: [{straight: 2.0}]
faults:
  - ranger: {index: 1, stuck: maximum}
