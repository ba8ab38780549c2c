# error: $FILE:2:7: name: must be one folder name of letters, digits, '_', '-' and '.' (it names the output folder out/<name>), not '/x'
name: "/x"
robot:
  start: [1.0, 1.0, 0]
