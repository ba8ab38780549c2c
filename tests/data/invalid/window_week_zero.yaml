# error: $FILE:6:52: world.boxes[0].window.weeks[0]: must be in 1..40001, not 0
robot:
  start: [1.0, 1.0, 0]
world:
  boxes:
    - {pose: [3, 3], window: {days: [Mon], weeks: [0, 1]}}
