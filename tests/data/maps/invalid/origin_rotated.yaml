# error: $FILE:4:23: origin[2]: rotated maps are not supported: yaw must be 0, not 0.5
image: map.pgm
resolution: 0.05
origin: [-10.0, -5.0, 0.5]
occupied_thresh: 0.65
free_thresh: 0.196
