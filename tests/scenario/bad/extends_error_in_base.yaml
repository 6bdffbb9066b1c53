# expect: bases/bad_radius.yaml:6: track.path[1].arc.radius must be > 0 (got -0.4)
extends: bases/bad_radius.yaml
name: inherits a bad arc
