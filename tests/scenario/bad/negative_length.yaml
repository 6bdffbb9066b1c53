# expect: 5: track.path[1].straight must be > 0 (got -0.5)
track:
  path:
    - straight: 1
    - straight: -0.5
  closed: false
