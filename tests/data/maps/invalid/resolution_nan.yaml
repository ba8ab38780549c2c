# error: 3:13: resolution: must be finite, not .nan
image: map.pgm
resolution: .nan
origin: [0, 0, 0]
occupied_thresh: 0.65
free_thresh: 0.196
