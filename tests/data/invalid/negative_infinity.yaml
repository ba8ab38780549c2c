# error: $FILE:5:13: places.desk[1]: must be a finite number, not -.inf
robot:
  start: [1.0, 1.0, 0]
places:
  desk: [3, -.inf, 0]
