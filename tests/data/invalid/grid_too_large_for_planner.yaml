# error: $FILE:2:1: planner.resolution: the world is too large for the path planner: its grid would have 1.6e+13 cells of 0.1 m, at most 100000000 fit (give planner.resolution a coarser value, or conditioning.grid a smaller size)
robot:
  start: [1.0, 1.0, 0]
conditioning:
  grid:
    origin: [0, 0]
    cell_size: 0.4
    size: [1000000, 1000000]
