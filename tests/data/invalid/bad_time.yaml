# error: $FILE:5:31: run.start.time: must be a time of day between 00:00 and 24:00, not '25:00'
robot:
  start: [1.0, 1.0, 0]
run:
  start: {weekday: Mon, time: "25:00"}
