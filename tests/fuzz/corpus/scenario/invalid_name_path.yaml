name: "../../x"
robot: {start: [1.0, 1.0, 0]}
