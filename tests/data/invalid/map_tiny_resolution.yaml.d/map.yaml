image: ../../../../assets/maps/depot.pgm
resolution: 1e-300
origin: [0, 0, 0]
occupied_thresh: 0.65
free_thresh: 0.196
