# error: $FILE:5:16: YAML syntax error: end of sequence flow not found (the '[' opened at 4:9 is not closed)
image: map.pgm
resolution: 0.05
origin: [0, 0, 0
occupied_thresh: 0.65
free_thresh: 0.196
