# expect: 2: unsupported `version: 3`
version: 3
track:
  path: [{straight: 1}]
  closed: false
