# expect: 5: track.path[1].straight must be a number, not true
track:
  path:
    - straight: 1
    - straight: yes
  closed: false
