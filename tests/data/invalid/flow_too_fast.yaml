# error: $FILE:8:17: world.crowds[0].speed_sd: speed + 2 speed_sd must not exceed 10 m/s
robot:
  start: [1.0, 1.0, 0]
world:
  crowds:
    - route: [[0, 5], [10, 5]]
      speed: 9
      speed_sd: 1
