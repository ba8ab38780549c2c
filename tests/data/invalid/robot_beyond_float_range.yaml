# error: $FILE:3:11: robot.start[0]: must be in [-10000, 10000], not 3.5e38
robot:
  start: [3.5e38, 0]
