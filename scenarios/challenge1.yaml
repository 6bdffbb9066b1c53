# Challenge 1 (paper, section II.B): on scenario one, complete two laps, turn around, complete
# one lap the other way, and stop on the start line.
version: 1
extends: track1.yaml
name: challenge1
description: Two laps, turn around, one lap the other way, stop at the start line.
seed: 1

robot:
  start: {at: 0.10}            # 10 cm past the start line, facing along the path

agent:
  tree: ../trees/seed_agent.xml

challenge:
  time_limit: 300
  goal:
    - laps: 2
    - turn_around
    - laps: 1
    - stop_at_start
