# error: $FILE:7:29: world.crowds[0].per_minute.Sat: unknown key (known keys: Fri, Mon, Thu, Tue, Wed)
robot:
  start: [1.0, 1.0, 0]
world:
  crowds:
    - route: [[0, 0], [5, 0]]
      per_minute: {Mon: 10, Sat: 3}
