# error: $FILE:4:4: YAML syntax error: end of sequence flow not found (the '[' opened at 3:10 is not closed)
robot:
  start: [1.0, 1.0, 0
run:
  days: 2
