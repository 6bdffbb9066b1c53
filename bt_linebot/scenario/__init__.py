"""Scenario DSL: YAML challenge files, validated and compiled once to a :class:`World`."""
