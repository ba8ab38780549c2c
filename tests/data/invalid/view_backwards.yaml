# error: $FILE:5:9: pictures.view: max must lie above and right of min
robot:
  start: [1.0, 1.0, 0]
pictures:
  view: {min: [5, 0], max: [2, 3]}
