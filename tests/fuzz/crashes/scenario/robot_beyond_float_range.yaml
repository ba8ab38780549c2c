# A robot just beyond the range of float: accepted, and Box2D aborts on its infinite float position.
robot: {start: [3.5e38, 0]}
