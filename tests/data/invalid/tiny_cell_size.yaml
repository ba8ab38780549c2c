# error: $FILE:6:16: conditioning.grid.cell_size: the world is too large for a conditioning grid of 1e-07 m cells (at most 1000000 a side): give conditioning.grid a larger cell_size, or its origin and size
robot:
  start: [1.0, 1.0, 0]
conditioning:
  grid:
    cell_size: 0.0000001
