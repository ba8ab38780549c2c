# A guide robot's working week in the depot of nav2's bringup (assets/maps/depot.yaml), the week the thesis
# aimed at: people crowd the aisle between two rows of shelves at lunch, a delivery box is left in the
# workshop's door on Tuesday and Thursday mornings, real pedestrians (the UCY zara01 recording) cross the
# entrance hall during the morning arrival, and a stair edge lies beside the way to the workshop.
# Units: metres, seconds, headings in degrees.
name: office_week
seed: 7
run:
  start: {weekday: Mon, time: "07:30"}
  days: 5

world:
  map: ../assets/maps/depot.yaml
  # A partition in front of the workshop with a door 0.84 m wide on the way there (one 0.4 m cell of the
  # grid holds every place where a robot's centre can pass it); the other way in is round the partition's
  # south end, 3 to 4 m longer each way.
  obstacles:
    - [[23.6, 11.0], [23.9, 11.0], [23.9, 12.98], [23.6, 12.98]]
    - [[23.6, 13.82], [23.9, 13.82], [23.9, 15.3], [23.6, 15.3]]
  boxes:
    - name: delivery
      size: [0.6, 0.8]
      pose: [23.75, 13.4, 0]        # left in the workshop's door, closing it
      window: {days: [Tue, Thu], from: "08:00", to: "12:00"}
  hazards:
    - name: stair edge
      polygon: [[9.0, 13.4], [12.0, 13.4], [12.0, 14.0], [9.0, 14.0]]
  crowds:
    - name: lunch
      route: [[24.0, 4.35], [14.0, 4.35], [12.5, 6.0]]   # out of the aisle towards the canteen
      window: {from: "12:00", to: "13:00"}
      per_minute: 30
      speed: 1.0
      speed_sd: 0.15
      lateral_spread: 0.25
  replays:
    - name: morning arrival
      file: ../assets/crowds/crowds_zara01.txt
      offset: [0.5, 4.5]
      scale: 0.45
      window: {from: "08:00", to: "09:30"}
      region: {min: [0.5, 6.0], max: [3.5, 8.5]}   # the west of the hall: the way round it is east

# The robot drives close to shelves all day: "I approach something" would mostly mean a shelf the map already
# shows, so only people approaching it count among the depth events.
interpreter:
  approach_events: false

robot:
  start: [3.0, 12.5, 0]

# A guide robot's navigation beyond the thesis's (docs/conditioning.md, "Defaults that differ"): after a bump
# it turns away, its planner marks where the bumper closed for the rest of the errand, and learned cost keeps
# its whole body out of a cell it learned to avoid.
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

# Errands every 15 minutes from 08:00 to 18:00, to each place in turn and back to the dock.
missions:
  dock: dock
  timeout: 600
  give_up_when_hurt: true  # a trip hurt 5 times in one cell is given up, the robot carried home
  errands:
    - to: [reception, storeroom, workshop]
      every_minutes: 15
      from: "08:00"
      until: "18:00"
