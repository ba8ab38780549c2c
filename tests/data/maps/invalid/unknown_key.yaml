# error: 4:1: rotation: unknown key (map_server keys are image, resolution, origin, negate, occupied_thresh, free_thresh and mode)
image: map.pgm
resolution: 0.05
rotation: 0
origin: [0, 0, 0]
occupied_thresh: 0.65
free_thresh: 0.196
