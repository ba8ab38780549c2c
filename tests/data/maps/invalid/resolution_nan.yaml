# error: $FILE:3:13: resolution: must be a finite number, not .nan
image: map.pgm
resolution: .nan
origin: [0, 0, 0]
occupied_thresh: 0.65
free_thresh: 0.196
