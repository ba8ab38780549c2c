# error: $FILE:2:1: a scenario must be a mapping of keys (world, robot, run, ...)
- robot
- world
