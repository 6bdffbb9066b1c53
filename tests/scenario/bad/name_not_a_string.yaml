# expect: 2: name must be a string, not a list
name: [challenge, one]
track:
  closed: false
  path: [{straight: 1}]
