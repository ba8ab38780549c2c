# A guide robot's working week on a real floor mapped by laser SLAM: the south wing of the third floor of
# the Gates Dell Complex, UT Austin (assets/maps/utexas_gdc_3.yaml), with its grey fans and speckle. Two
# corridors run east-west, north and south of two big rooms, joined by the west hall (where the dock is),
# the passage between the rooms and the east hall. People walk the north corridor at lunch, a pallet closes
# the south corridor on Tuesday and Thursday mornings, a stair strip 0.7 m deep lies along the way from the
# north corridor down to the kitchen, and real pedestrians (the UCY zara01 recording) cross the east hall
# during the morning arrival. docs/experiments.md gives the week, before and after.
# Units: metres, seconds, headings in degrees.
name: gdc_week
seed: 11
run:
  start: {weekday: Mon, time: "07:30"}
  days: 5

world:
  map: ../assets/maps/utexas_gdc_3.yaml
  unknown_space: planner_only
  boxes:
    - name: pallet
      size: [0.8, 1.4]
      pose: [-3.0, -12.3, 0]
      window: {days: [Tue, Thu], from: "08:00", to: "12:00"}
  hazards:
    - name: stair strip
      polygon: [[19.8, -10.3], [20.5, -10.3], [20.5, -6.5], [19.8, -6.5]]
  crowds:
    - name: lunch
      route: [[13.0, -4.8], [-6.0, -4.8]]
      window: {from: "12:00", to: "13:00"}
      per_minute: 20
      speed: 1.0
      speed_sd: 0.15
      lateral_spread: 0.25
  replays:
    - name: morning arrival
      file: ../assets/crowds/crowds_zara01.txt
      offset: [19.5, -11.5]
      scale: 0.45
      window: {from: "08:00", to: "09:30"}
      region: {min: [20.5, -10.0], max: [25.0, -6.0]}

robot:
  start: [-7.4, -8.5, 90]

places:
  dock: [-7.4, -8.5, 90]
  printer: [7.0, -12.25, 0]
  meeting: [17.5, -12.2, 0]
  lab: [-18.0, -4.7, 0]
  kitchen: [21.8, -8.5, 0]

missions:
  dock: dock
  timeout: 600
  errands:
    - to: [printer, kitchen, lab, meeting]
      every_minutes: 15
      from: "08:00"
      until: "18:00"
  give_up_when_hurt: true   # a trip hurt 5 times in one cell is given up, the robot carried home
  replan_hysteresis: 0.2    # V changing on the path ahead replans only when the path became 20 % dearer

# A SLAM map's speckle and the robot's own motion past it look like closing in: the depth rules look only at
# what the map does not explain.
interpreter:
  ignore_mapped: true
  bump_rearm_time: 0.5   # a contact that flickers while a person pushes on is one press

# A guide robot's navigation beyond the thesis's, as in office_week (docs/conditioning.md).
reflexes:
  turn_angle_deg: 45
planner:
  bump_radius: 0.1
  spread_learned: true
  forbid_above: 50   # a cell hurt twice in an hour (V 51) is kept out of while another way exists

# The V-maps show the south wing, where the week happens.
pictures:
  view: {min: [-21.0, -14.5], max: [26.5, -1.5]}
