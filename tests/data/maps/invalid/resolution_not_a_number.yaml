# error: $FILE:3:13: resolution: must be a number, not 'fine'
image: map.pgm
resolution: fine
origin: [0, 0, 0]
occupied_thresh: 0.65
free_thresh: 0.196
