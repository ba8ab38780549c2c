# error: $FILE:2:8: image: must be a text, not a list
image: [a.pgm, b.pgm]
resolution: 0.05
origin: [0, 0, 0]
occupied_thresh: 0.65
free_thresh: 0.196
