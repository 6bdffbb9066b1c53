# expect: 4: a path segment needs exactly one of `straight`, `arc`, `turn` (got `straight`, `turn`)
track:
  path:
    - {straight: 1, turn: 90}
  closed: false
