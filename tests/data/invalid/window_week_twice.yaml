# error: $FILE:6:45: world.boxes[0].window.weeks[2]: week 2 is given twice
robot:
  start: [1.0, 1.0, 0]
world:
  boxes:
    - {pose: [3, 3], window: {weeks: [2, 3, 2]}}
