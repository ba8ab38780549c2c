# error: $FILE:8:5: missions.errands: more than 10000 errands a day, the most there may be
robot:
  start: [1.0, 1.0, 0]
places:
  desk: [3.0, 1.0, 0]
missions:
  errands:
    - {to: desk, every_minutes: 0.1, from: "00:00", until: "24:00"}
