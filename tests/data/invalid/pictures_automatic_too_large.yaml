# error: $FILE:7:3: pictures: pixels_per_metre: left automatic, it draws the V-maps' 1000.6 m x 10.6 m at 20 px/m (about 1240 px across the width, kept within 20 to 130 px/m) as 20012 x 212 px, beyond 16384 px a side: give it a scale of at most 16.37 px/m, or set pictures.vmaps: none
robot:
  start: [1.0, 1.0, 0]
world:
  walls: [[[0, 0], [1000, 0]], [[0, 10], [1000, 10]]]
pictures:
  learning_curve: true
