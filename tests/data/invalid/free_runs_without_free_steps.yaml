# error: $FILE:6:19: world.free_run_steps: runs of steps need skip_free_steps: true
robot:
  start: [1.0, 1.0, 0]
world:
  skip_free_steps: false
  free_run_steps: 6
  walls:
    - [[0, 0], [4, 0]]
