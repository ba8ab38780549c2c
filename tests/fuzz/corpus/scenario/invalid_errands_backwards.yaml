# error: $FILE:8:7: missions.errands[0]: the errands must end after they start (from < until)
robot:
  start: [1.0, 1.0, 0]
places:
  desk: [3.0, 1.0, 0]
missions:
  errands:
    - to: desk
      every_minutes: 30
      from: "17:00"
      until: "09:00"
