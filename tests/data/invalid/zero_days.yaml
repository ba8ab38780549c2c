# error: $FILE:5:9: run.days: must be in 1..100000, not 0
robot:
  start: [1.0, 1.0, 0]
run:
  days: 0
