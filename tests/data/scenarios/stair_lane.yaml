# A lane 2.2 m wide with a stair strip 0.7 m deep along its north side for 5 m, and a goal in the far north
# corner: the planner, which knows nothing of the strip, cuts across its corner at a slant. A wheel drops,
# the robot backs off 0.25 m, which lifts the wheel off, plans the same line and drops again.
name: stair_lane
run: {start: {time: "10:00"}, days: 1}
world:
  walls:
    - [[0, 0], [9, 0]]
    - [[9, 0], [9, 2.2]]
    - [[9, 2.2], [0, 2.2]]
    - [[0, 2.2], [0, 0]]
  hazards:
    - {name: stair strip, polygon: [[2.0, 1.5], [7.0, 1.5], [7.0, 2.2], [2.0, 2.2]]}
robot:
  start: [0.5, 0.5, 0]
places: {dock: [0.5, 0.5, 0], far: [8.5, 1.9, 0]}
missions:
  errands:
    - {to: [far], every_minutes: 30, from: "10:00", until: "10:01"}
interpreter: {approach_events: false, approached_events: false}
pictures: {vmaps: none, learning_curve: false}
