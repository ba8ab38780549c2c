# error: $FILE:6:9: places.goal: cannot be reached from robot.start: the walls, obstacles and the map's occupied cells, kept 0.23 m (robot.radius 0.18 + planner.inflation_margin 0.05) clear, shut it off
# Two rooms with no door between them: every trip to the other room would end no_path.
robot:
  start: [1.0, 1.0, 0]
places:
  goal: [5.0, 1.0, 0]
world:
  walls:
    - [[0, 0], [6, 0]]
    - [[6, 0], [6, 3]]
    - [[6, 3], [0, 3]]
    - [[0, 3], [0, 0]]
    - [[3, 0], [3, 3]]
