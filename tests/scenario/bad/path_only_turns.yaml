# expect: 4: the path has no length
track:
  closed: false
  path:
    - turn: 90
    - turn: -45
