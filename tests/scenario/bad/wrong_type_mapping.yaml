# expect: 2: track must be a mapping (key: value pairs), not a list
track:
  - straight: 1
