# error: $FILE:6:7: world.walls[0]: a wall's two ends must differ
robot:
  start: [1.0, 1.0, 0]
world:
  walls:
    - [[1, 1], [1, 1]]
