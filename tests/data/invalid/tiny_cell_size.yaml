# error: $FILE: the world is too large for a conditioning grid of 1e-07 m cells
robot:
  start: [1.0, 1.0, 0]
conditioning:
  grid:
    cell_size: 0.0000001
