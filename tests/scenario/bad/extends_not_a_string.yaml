# expect: 2: `extends` must be a file name
extends: [a.yaml, b.yaml]
