# error: $FILE:5:18: occupied_thresh: must be in [0, 1], not 1.5
image: map.pgm
resolution: 0.05
origin: [0, 0, 0]
occupied_thresh: 1.5
free_thresh: 0.196
