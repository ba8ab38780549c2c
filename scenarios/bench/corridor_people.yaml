# Two corridors round a block of rooms, 16 m long, between a west hall (the dock) and an east hall (the
# lab): the north corridor is the short way, the south one 10 m longer. From late morning to early
# afternoon people come out of the rooms at the north corridor's east end and walk it west, more of them
# midweek: Poisson arrivals at a rate of each weekday's own. A robot that learns when the north corridor is
# crowded should take the south one then, and more readily midweek.
# Units: metres, seconds, headings in degrees.
name: corridor_people
seed: 1
run:
  start: {weekday: Mon, time: "07:30"}
  days: 15

world:
  walls:
    - [[0, 0], [20, 0]]
    - [[20, 0], [20, 8]]
    - [[20, 8], [0, 8]]
    - [[0, 8], [0, 0]]
  obstacles:
    - [[2.0, 2.0], [18.0, 2.0], [18.0, 5.0], [2.0, 5.0]]   # the rooms between the corridors
  crowds:
    - name: corridor crowd
      route: [[17.8, 6.5], [2.2, 6.5]]
      window: {from: "11:00", to: "14:00"}
      per_minute: {Mon: 1, Tue: 3, Wed: 6, Thu: 3, Fri: 1}
      speed: 1.1
      speed_sd: 0.15
      lateral_spread: 0.5

robot:
  start: [1.0, 6.0, 0]

reflexes:
  turn_angle_deg: 45
planner:
  bump_radius: 0.1
  spread_learned: true

places:
  dock: [1.0, 6.0, 0]
  lab: [19.0, 6.0, 180]

missions:
  dock: dock
  timeout: 600
  give_up_when_hurt: true
  errands:
    - to: [lab]
      every_minutes: 20
      from: "08:00"
      until: "18:00"

pictures:
  vmaps: none
