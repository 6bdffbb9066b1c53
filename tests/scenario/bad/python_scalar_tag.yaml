# expect: 3: could not determine a constructor
track:
  line_width: !!python/name:os.system
  path: [{straight: 1}]
