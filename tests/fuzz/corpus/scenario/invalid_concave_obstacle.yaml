# error: $FILE:6:7: world.obstacles[0]: the polygon must be convex, with no three points in a line
robot:
  start: [1.0, 1.0, 0]
world:
  obstacles:
    - [[0, 0], [2, 0], [1, 0.5], [2, 2], [0, 2]]
