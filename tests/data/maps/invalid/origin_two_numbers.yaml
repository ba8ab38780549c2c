# error: $FILE:4:9: origin: must be [x, y, yaw], three numbers
image: map.pgm
resolution: 0.05
origin: [1, 2]
occupied_thresh: 0.65
free_thresh: 0.196
