# error: $FILE:2:1: missing required key 'free_thresh'
image: map.pgm
resolution: 0.05
origin: [0, 0, 0]
occupied_thresh: 0.65
