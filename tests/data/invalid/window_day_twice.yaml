# error: $FILE:9:28: world.hazards[0].window.days[1]: Mon is given twice
robot:
  start: [1.0, 1.0, 0]
world:
  walls: [[[0, 0], [4, 0]], [[4, 0], [4, 4]], [[4, 4], [0, 4]], [[0, 4], [0, 0]]]
  hazards:
    - name: spill
      polygon: [[2.5, 2.5], [3.5, 2.5], [3.5, 3.5], [2.5, 3.5]]
      window: {days: [Mon, Mon]}
