# error: $FILE:4:3: robot.radius: given twice (first on line 3)
robot:
  radius: 0.2
  radius: 0.25
  start: [1.0, 1.0, 0]
