# error: $FILE:6:9: places.goal: lies off the planner's grid (x 0 to 4 m, y 0 to 4 m, over the conditioning grid and any map), where no path reaches
# On the grid's far edge, which belongs to no cell of it.
robot:
  start: [1.0, 1.0, 0]
places:
  goal: [4.0, 2.0, 0]
conditioning:
  grid: {origin: [0, 0], cell_size: 0.4, size: [10, 10]}
