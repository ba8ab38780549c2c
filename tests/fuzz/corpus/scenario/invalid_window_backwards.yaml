# error: $FILE:7:15: world.crowds[0].window: the window must end after it starts (from < to)
robot:
  start: [1.0, 1.0, 0]
world:
  crowds:
    - route: [[0, 0], [5, 0]]
      window: {from: "13:00", to: "12:00"}
