# error: $FILE.d/map.yaml:1:8: image: $FILE.d/depot.pgm: map too large: 400000 x 300000 pixels (at most 100000000)
robot:
  start: [1.0, 1.0, 0]
world:
  map: map_too_large.yaml.d/map.yaml
