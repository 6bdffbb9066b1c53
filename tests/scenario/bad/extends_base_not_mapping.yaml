# expect: bases/a_list.yaml:2: the top level must be a mapping
extends: bases/a_list.yaml
