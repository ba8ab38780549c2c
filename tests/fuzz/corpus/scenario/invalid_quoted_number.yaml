robot: {start: [1.0, 1.0, 0], radius: "0.2"}
