# error: $FILE:5:9: places.dock: puts the robot's disc across world.obstacles[0]
robot:
  start: [1.0, 1.0, 0]
places:
  dock: [5.5, 5.5, 0]
world:
  obstacles:
    - [[5.0, 5.0], [6.0, 5.0], [6.0, 6.0], [5.0, 6.0]]
