# error: $FILE:3:10: robot.start: lies off the map, beyond whose edge everything is solid
robot:
  start: [-1.0, 1.0, 0]
world:
  map: ../../../assets/maps/depot.yaml
