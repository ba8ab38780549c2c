# error: $FILE:6:16: conditioning.grid.cell_size: must be in (0, 100], not 0
robot:
  start: [1.0, 1.0, 0]
conditioning:
  grid:
    cell_size: 0
