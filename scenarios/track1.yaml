# Scenario one of the Micro-Rato line-follower (paper, section II.B): a simple closed loop.
#
# A 2.4 m x 1.2 m rounded rectangle driven counter-clockwise, so that the right-hand side of the
# direction of travel is the outside of the loop. It starts in the middle of the bottom straight,
# at (0, 0) heading east; the start line crosses the path there.
#
#          top straight, 1.6 m (challenge 2 puts its obstacle in the middle)
#        .-----------<-----------.
#       (                         )   corners: quarter arcs of radius 0.4 m
#        '-----------|----->-----'    bottom straight, 1.6 m; | = start line
#
# This file holds only the track; challenge1.yaml and challenge2.yaml extend it.
version: 1
name: track1
description: Scenario one, a 6.5 m rounded rectangle (2.4 m x 1.2 m), counter-clockwise.

track:
  line_width: 0.02
  start: {x: 0.0, y: 0.0, heading: 0}
  closed: true
  start_line: {length: 0.30}
  path:
    - straight: 0.8                       # second half of the bottom straight
    - arc: {radius: 0.4, angle: 90}       # bottom-right corner
    - straight: 0.4                       # right side
    - arc: {radius: 0.4, angle: 90}       # top-right corner
    - straight: 1.6                       # top straight, heading west
    - arc: {radius: 0.4, angle: 90}       # top-left corner
    - straight: 0.4                       # left side
    - arc: {radius: 0.4, angle: 90}       # bottom-left corner
    - straight: 0.8                       # first half of the bottom straight, back to the start line
