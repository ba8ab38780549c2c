# error: $FILE:5:8: world.map: file not found: maps/nowhere.yaml (relative to the scenario's folder)
robot:
  start: [1.0, 1.0, 0]
world:
  map: maps/nowhere.yaml
