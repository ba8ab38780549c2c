# error: $FILE:4:10: robot.start: is the dock (no place is named dock) and lies within 0.23 m (robot.radius 0.18 + planner.inflation_margin 0.05) of a wall, an obstacle, the map's occupied cells or the planner grid's edge, where that grid is blocked: no errand could end back here (move it farther away, name a dock among the places, or lower planner.inflation_margin)
# A start may lie in the inflation (a plan from it starts at the nearest free cell), but not when it is the dock.
robot:
  start: [0.2, 1.5, 0]
world:
  walls: [[[0, 0], [3, 0]], [[3, 0], [3, 3]], [[3, 3], [0, 3]], [[0, 3], [0, 0]]]
places:
  goal: [1.5, 1.5, 0]
missions:
  errands:
    - {to: goal, at: ["10:00"]}
