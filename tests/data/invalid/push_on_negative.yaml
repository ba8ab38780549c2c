# error: $FILE:9:29: missions.route.steps[0].push_on: must be in 0..100, not -1
robot:
  start: [1.0, 1.0, 0]
places:
  desk: [3.0, 1.0, 0]
missions:
  route:
    steps:
      - {to: desk, push_on: -1}
