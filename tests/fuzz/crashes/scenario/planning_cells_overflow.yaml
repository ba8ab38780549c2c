# The planner-size check of an infinite cell count casts it to long long: the message counts -9223372036854775808 cells.
robot: {start: [1, 1]}
conditioning:
  grid: {origin: [0, 0], cell_size: 1e300, size: [1000000, 1000000]}
