# expect: 5: a turn of 0 degrees does nothing
track:
  path:
    - straight: 1
    - turn: 0
    - straight: 1
  closed: false
