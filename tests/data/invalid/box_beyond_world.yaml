# error: $FILE:7:13: world.boxes[0].pose: the box reaches beyond 10000 m of the world's origin
robot:
  start: [1.0, 1.0, 0]
world:
  boxes:
    - size: [100, 100]
      pose: [9990, 0]
