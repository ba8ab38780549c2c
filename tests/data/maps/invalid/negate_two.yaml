# error: $FILE:5:9: negate: must be 0, 1, true or false, not '2'
image: map.pgm
resolution: 0.05
origin: [0, 0, 0]
negate: 2
occupied_thresh: 0.65
free_thresh: 0.196
