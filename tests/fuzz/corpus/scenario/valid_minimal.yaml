robot: {start: [1, 1]}
