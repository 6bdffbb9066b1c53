# expect: 4: the path does not close
track:
  closed: true
  path:
    - straight: 1.0
    - arc: {radius: 0.4, angle: 180}
    - straight: 1.0
    - arc: {radius: 0.4, angle: 170}
