# 16 grey levels with '#' comments in the PGM header, at an origin that is not zero.
image: grey_comments.pgm
resolution: 0.1
origin: [-1.5, 2.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
