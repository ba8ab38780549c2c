# error: $FILE:6:13: world.boxes[0].size: both sides must be > 0
robot:
  start: [1.0, 1.0, 0]
world:
  boxes:
    - size: [-0.3, 0.2]
      pose: [2, 2, 0]
