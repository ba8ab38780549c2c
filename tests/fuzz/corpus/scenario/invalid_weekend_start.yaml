# error: $FILE:5:20: run.start.weekday: must be a weekday Mon..Fri (the robot does not work weekends), not 'Sat'
robot:
  start: [1.0, 1.0, 0]
run:
  start: {weekday: Sat, time: "08:00"}
