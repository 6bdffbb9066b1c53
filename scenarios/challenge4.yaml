# Challenge 4 (paper, section II.B): challenge 3 with interruptions of the line.
#
# Two gaps of 25 cm and 30 cm on the top sides of the loops, each more than 0.3 m from the nearest
# curve, corner, cross or start line. The sharp 90 degree corners come with track2.yaml.
# Gap positions are arc lengths s along the path (track2.yaml lists where each segment begins):
# the right loop's top side runs from s = 1.7356 to 2.7356, the left loop's from 5.7662 to 6.7662.
version: 1
extends: challenge3.yaml
name: challenge4
description: Challenge 3 with a 25 cm and a 30 cm interruption of the line.
seed: 4

track:
  gaps:
    - {at: 2.1106, length: 0.25}    # right loop, top side: 0.375 m of line on either side
    - {at: 6.1162, length: 0.30}    # left loop, top side: 0.35 m of line on either side
