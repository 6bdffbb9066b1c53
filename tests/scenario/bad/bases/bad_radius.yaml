# A base file with a bad arc: the error must be reported here, not in the file that extends it.
track:
  closed: false
  path:
    - straight: 1.0
    - arc: {radius: -0.4, angle: 90}
