# error: $FILE:6:13: world.replays[0].file: not a regular file: /dev/null
robot:
  start: [1.0, 1.0, 0]
world:
  replays:
    - file: /dev/null
