# error: $FILE:6:14: free_thresh: must be below occupied_thresh (0.5), not 0.5
image: map.pgm
resolution: 0.05
origin: [0, 0, 0]
occupied_thresh: 0.5
free_thresh: 0.5
