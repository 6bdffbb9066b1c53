# expect: 5: YAML syntax
track:
  path:
    - straight: 1
   closed: false
