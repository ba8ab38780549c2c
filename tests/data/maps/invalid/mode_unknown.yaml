# error: $FILE:7:7: mode: must be trinary, scale or raw, not 'binary'
image: map.pgm
resolution: 0.05
origin: [0, 0, 0]
occupied_thresh: 0.65
free_thresh: 0.196
mode: binary
