# error: $FILE:5:8: world.map: the map reaches beyond 10000 m of the world's origin (its origin and size)
robot:
  start: [1.0, 1.0, 0]
world:
  map: map_far_away.yaml.d/map.yaml
