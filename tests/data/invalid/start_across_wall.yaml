# error: $FILE:3:10: robot.start: puts the robot's disc across world.walls[0]
robot:
  start: [1.0, 1.1, 0]
world:
  walls: [[[0, 1], [4, 1]]]
