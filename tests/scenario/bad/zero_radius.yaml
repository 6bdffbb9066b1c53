# expect: 4: track.path[0].arc.radius must be > 0 (got 0)
track:
  path:
    - arc: {radius: 0, angle: 90}
  closed: false
