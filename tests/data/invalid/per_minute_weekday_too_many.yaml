# error: $FILE:8:34: world.crowds[0].per_minute.Wed: too many people: more than 500000 arrivals in the window
robot:
  start: [1.0, 1.0, 0]
world:
  crowds:
    - route: [[0, 10], [10, 10]]
      window: {from: "12:00", to: "13:00"}
      per_minute: {Mon: 10, Wed: 10000}
