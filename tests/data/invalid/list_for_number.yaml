# error: $FILE:5:9: run.days: must be a whole number, not a list
robot:
  start: [1.0, 1.0, 0]
run:
  days: [1, 2]
