# error: $FILE:2:1: a map_server file must be a mapping of keys (image, resolution, origin, occupied_thresh, free_thresh, ...)
- image: map.pgm
- resolution: 0.05
