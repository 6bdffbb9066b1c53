# expect: 4: unknown key `colour` in track; expected one of: line_width
track:
  path: [{straight: 1}]
  colour: white
  closed: false
