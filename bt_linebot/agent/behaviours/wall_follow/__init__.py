"""The steps of going round an obstacle (the paper's OBSTACLE state), composed as a subtree in XML.

approach (confirm the obstacle is close, remember where) -> rotate right 90 -> until the right line
is found again: follow the wall on the left, or turn a corner -> rejoin the line.
"""
