# error: $FILE:2:7: name: must be valid UTF-8 text
name: café
robot:
  start: [1.0, 1.0, 0]
