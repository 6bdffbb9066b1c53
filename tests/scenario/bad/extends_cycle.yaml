# expect: bases/cycle_b.yaml:2: `extends` cycle
extends: bases/cycle_b.yaml
