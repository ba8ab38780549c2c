# error: $FILE:7:34: world.crowds[0].per_minute.Tue: must be >= 0
robot:
  start: [1.0, 1.0, 0]
world:
  crowds:
    - route: [[0, 0], [5, 0]]
      per_minute: {Mon: 10, Tue: -1}
