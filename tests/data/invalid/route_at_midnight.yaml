# error: $FILE:10:12: missions.route.start: must be a time of day from 00:00 to 23:59:59, not '24:00' (24:00 would be the next weekday's 00:00)
run:
  start: {weekday: Fri}
robot:
  start: [1.0, 1.0, 0]
places:
  desk: [3.0, 1.0, 0]
missions:
  route:
    start: "24:00"
    steps: [{to: desk}]
