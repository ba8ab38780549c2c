point: &p [1.0, 1.0, 0]
robot: {start: *p}
places: {home: *p, away: [3, 1]}
missions:
  dock: home
  route: {start: "10:00", steps: [{to: away}, {to: home, trigger: back_at_start}]}
world:
  walls: [[[0, 0], [4, 0]], [[4, 0], [4, 2]]]
  obstacles: [[[2, 1.5], [2.5, 1.5], [2.25, 1.9]]]
