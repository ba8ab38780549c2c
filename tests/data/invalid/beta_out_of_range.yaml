# error: $FILE:5:18: conditioning.beta.danger: must be in (0, 1], not 1.5
robot:
  start: [1.0, 1.0, 0]
conditioning:
  beta: {danger: 1.5}
