# A robot at 1e308 m: the default grid gets an infinite origin (Grid asserts) and the refusal counts "-nan" cells.
robot: {start: [1e308, 1]}
