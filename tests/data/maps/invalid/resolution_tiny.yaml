# error: $FILE:3:13: resolution: must be in [0.001, 100], not 1e-300
image: map.pgm
resolution: 1e-300
origin: [0, 0, 0]
occupied_thresh: 0.65
free_thresh: 0.196
