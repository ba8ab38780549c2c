# error: $FILE:6:9: places.dock: lies in world.hazards[0], there at every hour: the robot would drop a wheel here
# A hole at the dock that is always there: every day would begin and end with a wheel drop.
robot:
  start: [2.0, 2.0, 0]
places:
  dock: [1.0, 1.0, 0]
world:
  walls: [[[0, 0], [4, 0]], [[4, 0], [4, 4]], [[4, 4], [0, 4]], [[0, 4], [0, 0]]]
  hazards:
    - {name: hole, polygon: [[0.5, 0.5], [1.5, 0.5], [1.5, 1.5], [0.5, 1.5]]}
