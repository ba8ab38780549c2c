# error: $FILE:4:4: YAML syntax error: end of map not found
robot:
  start: [1.0, 1.0, 0]
   radius: 0.2
