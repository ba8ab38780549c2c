# Three weeks of the office week's depot (../office_week.yaml) whose schedule changes after two: the lunch
# crowd moves from 12:00 to 13:00, the delivery box stops coming, and on the second Wednesday morning a
# spill lies in the hall on the way to reception. The stair edge stays. Learning, change and recovery can
# all be seen in the one run. Units: metres, seconds, headings in degrees.
name: office_change
seed: 1
run:
  start: {weekday: Mon, time: "07:30"}
  days: 15

world:
  map: ../../assets/maps/depot.yaml
  obstacles:
    - [[23.6, 11.0], [23.9, 11.0], [23.9, 12.98], [23.6, 12.98]]
    - [[23.6, 13.82], [23.9, 13.82], [23.9, 15.3], [23.6, 15.3]]
  boxes:
    - name: delivery
      size: [0.6, 0.8]
      pose: [23.75, 13.4, 0]        # in the workshop's door, closing it
      window: {days: [Tue, Thu], weeks: [1, 2], from: "08:00", to: "12:00"}
  hazards:
    - name: stair edge
      polygon: [[9.0, 13.4], [12.0, 13.4], [12.0, 14.0], [9.0, 14.0]]
    - name: spill
      polygon: [[2.4, 4.0], [4.2, 4.0], [4.2, 4.8], [2.4, 4.8]]
      window: {first_day: 8, last_day: 8, from: "08:00", to: "12:00"}   # the second Wednesday morning
  crowds:
    - name: lunch
      route: [[24.0, 4.35], [14.0, 4.35], [12.5, 6.0]]
      window: {weeks: [1, 2], from: "12:00", to: "13:00"}
      per_minute: 30
      speed: 1.0
      speed_sd: 0.15
      lateral_spread: 0.25
    - name: late lunch
      route: [[24.0, 4.35], [14.0, 4.35], [12.5, 6.0]]
      window: {weeks: [3], from: "13:00", to: "14:00"}
      per_minute: 30
      speed: 1.0
      speed_sd: 0.15
      lateral_spread: 0.25
  replays:
    - name: morning arrival
      file: ../../assets/crowds/crowds_zara01.txt
      offset: [0.5, 4.5]
      scale: 0.45
      window: {from: "08:00", to: "09:30"}
      region: {min: [0.5, 6.0], max: [3.5, 8.5]}

interpreter:
  approach_events: false

robot:
  start: [3.0, 12.5, 0]

reflexes:
  turn_angle_deg: 45
planner:
  bump_radius: 0.1
  spread_learned: true

places:
  dock: [3.0, 12.5, 0]
  reception: [3.5, 2.0, 0]
  workshop: [26.0, 13.0, 0]
  storeroom: [27.0, 4.35, 0]

missions:
  dock: dock
  timeout: 600
  give_up_when_hurt: true
  errands:
    - to: [reception, storeroom, workshop]
      every_minutes: 15
      from: "08:00"
      until: "18:00"

pictures:
  vmaps: none
