# expect: 5: an arc must turn: `angle` is 0
track:
  path:
    - straight: 1
    - arc: {radius: 0.5, angle: 0}
  closed: false
