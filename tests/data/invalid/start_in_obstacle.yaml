# error: $FILE:3:10: robot.start: puts the robot's disc across world.obstacles[0]
robot:
  start: [5.5, 5.5, 0]
world:
  obstacles:
    - [[5.0, 5.0], [6.0, 5.0], [6.0, 6.0], [5.0, 6.0]]
