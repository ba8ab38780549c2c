# error: $FILE.d/people.txt:3: expected 4 columns 'frame pedestrian x y', found 3
robot:
  start: [1.0, 1.0, 0]
world:
  replays:
    - file: replay_bad_row.yaml.d/people.txt
      window: {from: "08:00", to: "09:00"}
