# error: $FILE:9:13: missions.route.driver: must be planner or thesis, not 'person'
robot:
  start: [1.0, 1.0, 0]
places:
  desk: [2.0, 1.0]
missions:
  route:
    start: "10:00"
    driver: person
    steps:
      - {to: desk}
