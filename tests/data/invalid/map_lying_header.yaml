# error: $FILE.d/map.yaml:1:8: image: $FILE.d/depot.pgm: PGM header promises 64 x 48 pixels of 1 byte (3072 bytes) but only 100 follow
robot:
  start: [1.0, 1.0, 0]
world:
  map: map_lying_header.yaml.d/map.yaml
