# Written after the other benchmark scenarios and run once, as it came, with no model tuned on it: three
# weeks in room 309 of a real office and the corridor beyond it (assets/maps/ekumen_hq_room_309.yaml, a
# Cartographer SLAM map with grey unknown space). A stand-up meeting walks round the room's middle every
# morning, a cleaning cart stands against the corridor's north wall on Tuesday and Thursday afternoons except in the second
# week, and from the second week a cable lies across the corridor's south half. Units: metres, seconds,
# headings in degrees.
name: unseen_room
seed: 1
run:
  start: {weekday: Mon, time: "07:30"}
  days: 15

world:
  map: ../../assets/maps/ekumen_hq_room_309.yaml
  unknown_space: planner_only
  boxes:
    - name: cleaning cart
      size: [0.9, 0.6]
      pose: [7.0, 0.6, 0]
      window: {days: [Tue, Thu], weeks: [1, 3], from: "13:00", to: "15:00"}
  hazards:
    - name: cable
      polygon: [[5.0, -0.8], [5.4, -0.8], [5.4, 0.1], [5.0, 0.1]]
      window: {weeks: [2, 3]}
  crowds:
    - name: stand-up meeting
      route: [[-1.0, 0.0], [1.5, 0.0], [1.5, 2.5], [-1.0, 2.5], [-1.0, 0.0]]
      window: {from: "09:30", to: "10:00"}
      per_minute: 8
      speed: 0.5
      speed_sd: 0.1
      lateral_spread: 0.3

interpreter:
  ignore_mapped: true

robot:
  start: [0.2, 1.4, 0]

places:
  dock: [0.2, 1.4, 0]
  corridor end: [10.5, 0.6, 180]
  window desk: [-0.5, 2.8, 90]
  door: [2.4, -0.6, 0]

missions:
  dock: dock
  timeout: 600
  give_up_when_hurt: true
  errands:
    - to: [corridor end, window desk, door]
      every_minutes: 20
      from: "08:00"
      until: "18:00"

pictures:
  vmaps: none
