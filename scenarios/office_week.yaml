# A guide robot's working week in the depot of nav2's bringup (assets/maps/depot.yaml): people crowd an
# aisle corner at lunch, a delivery box blocks a gap on Tuesday and Thursday mornings, real pedestrians
# (the UCY zara01 recording) cross the entrance hall during the morning arrival, and a stair edge lies
# beside one route. Units: metres, seconds, headings in degrees.
name: office_week
seed: 7
run:
  start: {weekday: Mon, time: "07:30"}
  days: 5

world:
  map: ../assets/maps/depot.yaml
  boxes:
    - name: delivery
      size: [0.8, 0.6]
      pose: [16.9, 4.4, 0]          # in the gap between the first two shelves of the lower row
      window: {days: [Tue, Thu], from: "08:00", to: "12:00"}
  hazards:
    - name: stair edge
      polygon: [[9.0, 11.0], [11.0, 11.0], [11.0, 11.6], [9.0, 11.6]]
  crowds:
    - name: lunch
      route: [[13.6, 10.0], [14.4, 7.0], [14.4, 6.4], [20.0, 6.4]]
      window: {from: "12:00", to: "13:00"}
      per_minute: 6
      speed: 1.0
      speed_sd: 0.15
      lateral_spread: 0.3
  replays:
    - name: morning arrival
      file: ../assets/crowds/crowds_zara01.txt
      offset: [0.5, 0.5]
      scale: 0.45
      window: {from: "08:00", to: "09:30"}
      region: {min: [0.5, 0.5], max: [7.5, 6.0]}

robot:
  start: [3.0, 12.0, 0]

places:
  dock: [3.0, 12.0, 0]
  reception: [4.0, 3.0, 0]
  workshop: [22.0, 12.5, 0]
  storeroom: [21.0, 7.5, 0]

# Errands every 15 minutes from 08:00 to 18:00, to each place in turn and back to the dock.
missions:
  dock: dock
  timeout: 600
  errands:
    - to: [reception, workshop, storeroom]
      every_minutes: 15
      from: "08:00"
      until: "18:00"
