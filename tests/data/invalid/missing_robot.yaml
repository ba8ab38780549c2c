# error: $FILE:2:1: missing required key 'robot'
world:
  walls:
    - [[0, 0], [4, 0]]
