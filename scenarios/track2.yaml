# Scenario two of the Micro-Rato line-follower (paper, section II.B): a figure-eight with crosses,
# tight curves and sharp corners.
#
#   +-----<-----.         .----->-----+     - two loops joined by two 1 m diagonals that
#   |            \       /            |       cross at 90 degrees in their middles: a real
#   =              \   /              =       cross (X)
#   |                X                |     - = : crossing bars (marks) in the middle of
#   |              /   \              |       each outer side: two more crosses
#   +----|--->---'       '-----<------+     - four arcs of radius 0.15 m (tight curves)
#      start line                           - four sharp 90 degree corners (`turn`, +)
#
# The robot starts on the bottom of the left loop heading east, drives the left loop
# counter-clockwise and the right loop clockwise. Every cross sits on a straight with at least
# 0.39 m of straight on both sides, and apart from the crosses no two parts of the track come
# closer than 0.30 m.
#
# This file holds only the track; challenge3.yaml and challenge4.yaml extend it.
version: 1
name: track2
description: Scenario two, an 8 m figure-eight with one self-cross, two crossing bars, tight arcs and sharp corners.

track:
  line_width: 0.02
  start: {x: 0.0, y: 0.0, heading: 0}
  closed: true
  start_line: {length: 0.30}
  path:
    # s = 0: middle of the left loop's bottom side, heading east
    - straight: 0.5
    - arc: {radius: 0.15, angle: 45}      # tight curve onto the diagonal (heading 45)
    - straight: 1.0                       # diagonal; crosses the other diagonal at its middle
    - arc: {radius: 0.15, angle: -45}     # tight curve, now heading east
    - straight: 1.0                       # right loop, top side
    - turn: -90                           # sharp corner
    - straight: 0.795                     # right loop, outer side (crossing bar in its middle)
    - turn: -90                           # sharp corner
    - straight: 1.0                       # right loop, bottom side, heading west
    - arc: {radius: 0.15, angle: -45}     # tight curve onto the other diagonal (heading 135)
    - straight: 1.0                       # diagonal through the cross
    - arc: {radius: 0.15, angle: 45}      # tight curve, now heading west
    - straight: 1.0                       # left loop, top side
    - turn: 90                            # sharp corner
    - straight: 0.795                     # left loop, outer side (crossing bar in its middle)
    - turn: 90                            # sharp corner
    - straight: 0.5                       # back to the start line
  marks:                                  # crossing bars: s = middle of each outer side
    - {at: 3.1331, length: 0.30, angle: 90}
    - {at: 7.1637, length: 0.30, angle: 90}
