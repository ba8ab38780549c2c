# error: $FILE:8:14: world.replays[0].scale: the replayed tracks reach 10240 m from the world's origin, beyond 10000 m: check scale and offset
robot:
  start: [1.0, 1.0, 0]
world:
  replays:
    - file: replay_far_away.yaml.d/people.txt
      offset: [9990, 0]
      scale: 100
