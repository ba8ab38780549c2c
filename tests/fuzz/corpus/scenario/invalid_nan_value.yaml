# error: $FILE:3:11: robot.start[0]: must be a finite number, not .nan
robot:
  start: [.nan, 1.0, 0]
