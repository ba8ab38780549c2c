# error: $FILE:5:8: world.map: not a regular file: /dev/zero
robot:
  start: [1.0, 1.0, 0]
world:
  map: /dev/zero
