# error: $FILE:5:19: world.free_run_steps: must be in 1..60, not 61
robot:
  start: [1.0, 1.0, 0]
world:
  free_run_steps: 61
