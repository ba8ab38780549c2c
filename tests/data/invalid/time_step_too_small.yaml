# error: $FILE:4:12: time_step: must be in [1e-04, 0.1], not 1e-300
robot:
  start: [1.0, 1.0, 0]
time_step: 1e-300
