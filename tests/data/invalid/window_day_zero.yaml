# error: $FILE:7:27: world.hazards[0].window.first_day: must be in 1..200000, not 0
robot:
  start: [1.0, 1.0, 0]
world:
  hazards:
    - polygon: [[2, 2], [3, 2], [3, 3]]
      window: {first_day: 0}
