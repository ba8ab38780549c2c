# error: $FILE:4:11: robot.radius: must be a number, not 'big'
robot:
  start: [1.0, 1.0, 0]
  radius: big
