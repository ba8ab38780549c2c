# error: $FILE:7:21: pictures.pixels_per_metre: a V-map of 30.01 m x 10.01 m at 1000 px/m would be 30012 x 10012 px; choose a scale that gives 1 to 16384 px a side
robot:
  start: [1.0, 1.0, 0]
world:
  walls: [[[0, 0], [30, 0]], [[0, 10], [30, 10]]]
pictures:
  pixels_per_metre: 1000
