# expect: 6: YAML syntax
track:
  path: [
    {straight: 1.0},
    {straight: 2.0}
