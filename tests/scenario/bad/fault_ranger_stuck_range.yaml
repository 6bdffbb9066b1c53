# expect: 6: faults[0].ranger.stuck must be a reading the ranger can give, 8..80 cm (got 300)
track:
  closed: false
  path: [{straight: 2.0}]
faults:
  - ranger: {index: 1, stuck: 300}
