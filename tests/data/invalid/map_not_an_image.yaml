# error: $FILE.d/map.yaml:1:8: image: $FILE.d/depot.png: not an image map_server can read (groundhog reads PGM and PNG)
robot:
  start: [1.0, 1.0, 0]
world:
  map: map_not_an_image.yaml.d/map.yaml
