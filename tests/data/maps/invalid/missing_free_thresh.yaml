# error: 2:1: free_thresh: missing (map_server needs it)
image: map.pgm
resolution: 0.05
origin: [0, 0, 0]
occupied_thresh: 0.65
