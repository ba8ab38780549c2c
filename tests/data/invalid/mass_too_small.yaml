# error: $FILE:4:9: robot.mass: must be in [0.1, 1000], not 1e-38
robot:
  start: [1.0, 1.0, 0]
  mass: 1e-38
