# error: $FILE:7:41: world.crowds[0].window.last_day: the window must end on or after its first day (first_day <= last_day)
robot:
  start: [1.0, 1.0, 0]
world:
  crowds:
    - route: [[0, 0], [5, 0]]
      window: {first_day: 10, last_day: 9}
