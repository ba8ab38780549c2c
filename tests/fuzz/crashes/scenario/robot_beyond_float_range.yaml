# A robot beyond the range of float: the default grid gets an infinite origin, Box2D an infinite position.
robot: {start: [1e308, 1]}
