# error: $FILE:3:11: robot.radius: must be a number, not the text "0.2" (write numbers without quotes)
robot:
  radius: "0.2"
  start: [1.0, 1.0, 0]
