# error: $FILE:8:15: world.hazards[0].window: the window must end after it starts (from < to)
robot:
  start: [1.0, 1.0, 0]
world:
  hazards:
    - name: spill
      polygon: [[2, 2], [3, 2], [3, 3]]
      window: {from: "10:00", to: "09:00"}
