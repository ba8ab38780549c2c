# error: $FILE:7:9: places.goal: lies within 0.23 m (robot.radius 0.18 + planner.inflation_margin 0.05) of a wall, an obstacle, the map's occupied cells or the planner grid's edge, where that grid is blocked: no plan can end here (move it farther away, or lower planner.inflation_margin)
# The robot's disc fits 0.2 m from the wall, but the planner keeps 0.23 m clear: every trip there would end
# goal_blocked.
robot:
  start: [1.0, 1.0, 0]
places:
  goal: [0.2, 2.0, 0]
world:
  walls: [[[0, 0], [3, 0]], [[3, 0], [3, 3]], [[3, 3], [0, 3]], [[0, 3], [0, 0]]]
