# error: $FILE:3:11: robot.radius: out of range: 1e309 is beyond the largest number there is, about 1.8e308
robot:
  radius: 1e309
  start: [1.0, 1.0, 0]
