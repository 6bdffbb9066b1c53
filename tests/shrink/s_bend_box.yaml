# The S-bend case of issue 10: an S-bend of radius 0.2 m whose last curve ends at a box on the line.
# The seed tree clips the box while still turning, circles it and is judged reversed, every seed.
version: 1
name: s-bend-box
description: A loop with an S-bend of radius 0.2 m and a box at the end of its last curve; two laps, then stop.
seed: 1
track:
  start: {x: 0, y: 0, heading: 0}
  path:
    - straight: 0.8                     # s = 0 .. 0.8
    - arc: {radius: 0.2, angle: 90}     # the S-bend: s = 0.8 .. 1.114
    - arc: {radius: 0.2, angle: -90}    # its last curve: s = 1.114 .. 1.428
    - straight: 0.6
    - arc: {radius: 0.4, angle: 180}
    - straight: 1.8
    - arc: {radius: 0.6, angle: 180}
  gaps:
    - {at: 3.6, length: 0.25}           # on the long straight, far from the box
  marks:
    - {at: 4.4, length: 0.30, angle: 90}
obstacles:
  - box: {at: 1.40, offset: 0.0, size: [0.20, 0.20]} # at the end of the S-bend's last curve
  - circle: {at: 5.9, offset: 0.0, radius: 0.06}         # on the last curve's way back, harmless
challenge:
  time_limit: 200
  goal: [{laps: 2}, stop_at_start]
