# error: $FILE:2:8: image: must name the image file
image: ""
resolution: 0.05
origin: [0, 0, 0]
occupied_thresh: 0.65
free_thresh: 0.196
