# Challenge 3 (paper, section II.B): on scenario two, with its crosses and tight curves, complete
# two laps and stop on the start line.
version: 1
extends: track2.yaml
name: challenge3
description: Two laps of the figure-eight (crosses, tight arcs, sharp corners), then stop at the start line.
seed: 3

robot:
  start: {at: 0.10}

agent:
  tree: ../trees/seed_agent.xml

challenge:
  time_limit: 300
  goal:
    - laps: 2
    - stop_at_start
