# expect: 5: that is an absurd size
track:
  closed: false
  path:
    - straight: 1000
