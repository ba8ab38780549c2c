# error: $FILE:4:13: origin[1]: must be a finite number, not .inf
image: map.pgm
resolution: 0.05
origin: [0, .inf, 0]
occupied_thresh: 0.65
free_thresh: 0.196
