# error: 2:8: image: must be the image's file name
image: [a.pgm, b.pgm]
resolution: 0.05
origin: [0, 0, 0]
occupied_thresh: 0.65
free_thresh: 0.196
