# error: $FILE:4:11: robot.radius: must be in [0.05, 2], not 0
robot:
  start: [1.0, 1.0, 0]
  radius: 0
