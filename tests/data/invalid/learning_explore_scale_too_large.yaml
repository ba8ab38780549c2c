# error: $FILE:7:12: learning.explore.scale: must be in [0, 1], not 2
robot:
  start: [1.0, 1.0, 0]
learning:
  explore:
    after_s: 3600
    scale: 2
