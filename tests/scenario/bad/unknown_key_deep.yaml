# expect: 6: unknown key `radus` in track.path[1].arc; did you mean `radius`?
track:
  closed: false
  path:
    - straight: 1
    - arc: {radus: 0.4,
            angle: 90}
