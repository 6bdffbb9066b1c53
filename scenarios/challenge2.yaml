# Challenge 2 (paper, section II.B): challenge 1 with an obstacle on the line.
#
# A 20 cm box sits on the middle of the top straight (0.8 m from either end). Driving
# counter-clockwise the robot meets it first and goes around it with the box on its left, i.e. it
# passes on the outside of the loop (more than 0.6 m of free floor there). After turning around it
# meets the box travelling the other way and passes on its own right again: the inside of the loop,
# where the bottom straight is 1.1 m away.
version: 1
extends: challenge1.yaml
name: challenge2
description: Challenge 1 with a 20 cm box on the middle of the top straight.

obstacles:
  - box: {center: [0.0, 1.2], size: [0.20, 0.20]}
