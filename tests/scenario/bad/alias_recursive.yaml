# expect: 2: recursive alias
a: &a [1, *a]
