# expect: 3: unknown key `trak` in the scenario; did you mean `track`?
name: typo
trak:
  path: [{straight: 1}]
