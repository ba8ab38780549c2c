name: office-week_2.v1
robot: {start: [1.0, 1.0, 0]}
