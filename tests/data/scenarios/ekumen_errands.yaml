# A day of errands in a real room mapped by Cartographer (assets/maps/ekumen_hq_room_309.yaml), with nobody
# in it: every depth event would be the map itself, its speckle and the robot's own motion past it.
name: ekumen_errands
run: {start: {time: "08:00"}, days: 1}
world: {map: ../../../assets/maps/ekumen_hq_room_309.yaml}
robot: {start: [-1.46, -0.85, 0]}
places: {dock: [-1.46, -0.85, 0], far: [11.44, 0.8, 0], middle: [1.69, -0.1, 0]}
interpreter: {approach_events: true}
missions:
  errands:
    - {to: [far, middle], every_minutes: 20, from: "08:30", until: "17:00"}
conditioning: {enabled: false}
pictures: {vmaps: none, learning_curve: false}
