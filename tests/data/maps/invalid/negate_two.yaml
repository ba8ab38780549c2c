# error: 5:9: negate: must be 0 or 1
image: map.pgm
resolution: 0.05
origin: [0, 0, 0]
negate: 2
occupied_thresh: 0.65
free_thresh: 0.196
