# error: $FILE.d/people.txt:2: x must be finite, not nan
robot:
  start: [1.0, 1.0, 0]
world:
  replays:
    - file: replay_nan.yaml.d/people.txt
