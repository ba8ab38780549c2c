# error: $FILE:6:16: sensors.depth.max_range: must be a finite number, not .inf
robot:
  start: [1.0, 1.0, 0]
sensors:
  depth:
    max_range: .inf
