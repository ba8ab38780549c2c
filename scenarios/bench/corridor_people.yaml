# Two corridors round a block of rooms, 20 m long: the north one is the short way from the dock to the lab
# at its east end, the south one 12 m longer. People walk the north corridor from late morning to early
# afternoon every day, more of them midweek: Poisson arrivals at a rate of each weekday's own. A robot that
# learns when the north corridor is crowded should take the south one then, and more readily midweek.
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
    - [[2.0, 2.4], [18.0, 2.4], [18.0, 5.6], [2.0, 5.6]]   # the rooms between the corridors
  crowds:
    - name: corridor crowd
      route: [[19.5, 6.8], [0.5, 6.8]]
      window: {from: "11:00", to: "14:00"}
      per_minute: {Mon: 2, Tue: 5, Wed: 10, Thu: 5, Fri: 2}
      speed: 1.1
      speed_sd: 0.15
      lateral_spread: 0.5

robot:
  start: [1.0, 6.8, 0]

reflexes:
  turn_angle_deg: 45
planner:
  bump_radius: 0.1
  spread_learned: true

places:
  dock: [1.0, 6.8, 0]
  lab: [19.0, 6.8, 180]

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
