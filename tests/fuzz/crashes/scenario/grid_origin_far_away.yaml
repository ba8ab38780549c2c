# A grid origin far from the world, no size: Reader::read_grid casts 2.5e300 cells to int64.
robot: {start: [1, 1]}
conditioning:
  grid: {origin: [-1e300, 0]}
