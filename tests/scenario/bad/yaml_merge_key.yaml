# expect: 4: YAML merge keys (`<<`) are not supported
base: &base {straight: 1}
track:
  <<: *base
