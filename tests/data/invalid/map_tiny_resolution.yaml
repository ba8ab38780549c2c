# error: $FILE.d/map.yaml:2:13: resolution: must be in [0.001, 100], not 1e-300
robot:
  start: [1.0, 1.0, 0]
world:
  map: map_tiny_resolution.yaml.d/map.yaml
