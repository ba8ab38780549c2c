# error: $FILE:4:1: rotation: unknown key (known keys: free_thresh, image, mode, negate, occupied_thresh, origin, resolution)
image: map.pgm
resolution: 0.05
rotation: 0
origin: [0, 0, 0]
occupied_thresh: 0.65
free_thresh: 0.196
