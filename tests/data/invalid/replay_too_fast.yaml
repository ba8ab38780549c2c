# error: $FILE:7:14: world.replays[0].scale: pedestrian 1 would move at 14 m/s, faster than 10 m/s: check scale and the frame timing
robot:
  start: [1.0, 1.0, 0]
world:
  replays:
    - file: replay_too_fast.yaml.d/people.txt
      scale: 50
