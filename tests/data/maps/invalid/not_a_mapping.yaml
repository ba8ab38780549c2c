# error: 2:1: expected a map_server mapping with the keys image, resolution, origin, occupied_thresh and free_thresh
- image: map.pgm
- resolution: 0.05
