# error: $FILE:6:7: world.obstacles[0]: the polygon's corners must be at least 5 mm apart
robot:
  start: [1.0, 1.0, 0]
world:
  obstacles:
    - [[3.0, 3.0], [3.002, 3.0], [3.0, 4.0]]
