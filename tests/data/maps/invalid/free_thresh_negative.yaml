# error: $FILE:6:14: free_thresh: must be in [0, 1], not -0.1
image: map.pgm
resolution: 0.05
origin: [0, 0, 0]
occupied_thresh: 0.65
free_thresh: -0.1
