# error: $FILE:8:19: world.crowds[0].per_minute: too many people: more than 500000 arrivals in the window
robot:
  start: [1.0, 1.0, 0]
world:
  crowds:
    - route: [[0, 5], [10, 5]]
      window: {from: "12:00", to: "13:00"}
      per_minute: 10000
