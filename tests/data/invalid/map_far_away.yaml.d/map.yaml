image: grey_comments.pgm
resolution: 0.1
origin: [20000.0, 0.0, 0.0]
occupied_thresh: 0.65
free_thresh: 0.196
