# error: $FILE: a map_server file must be a mapping of keys (image, resolution, origin, occupied_thresh, free_thresh, ...)
