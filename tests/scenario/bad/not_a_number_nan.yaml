# expect: 4: must be a finite number, not nan
track:
  path:
    - straight: .nan
  closed: false
