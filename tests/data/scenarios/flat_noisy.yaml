# A small flat of two rooms joined by a door 1.2 m wide, a cat lying in the door all day, and odometry that
# drifts: the robot's belief, which its planner and its memory use, wanders from where it is. The robot
# carries the guide robot's navigation of gdc_week (scenarios/gdc_week.yaml).
name: flat_noisy
run: {start: {time: "08:00"}, days: 5}
world:
  walls:
    - [[0, 0], [8, 0]]
    - [[8, 0], [8, 4]]
    - [[8, 4], [0, 4]]
    - [[0, 4], [0, 0]]
    - [[4, 0], [4, 1.4]]
    - [[4, 2.6], [4, 4]]
  boxes:
    - {name: cat, size: [0.5, 0.5], pose: [4.0, 2.25, 0]}
robot:
  start: [1.0, 1.0, 0]
  odometry_noise: {translation: 0.01}
places: {dock: [1.0, 1.0, 0], kitchen: [7.0, 3.0, 0], desk: [2.0, 3.2, 0]}
missions:
  give_up_when_hurt: true
  replan_hysteresis: 0.2
  errands:
    - {to: [kitchen, desk], every_minutes: 30, from: "08:30", until: "18:00"}
interpreter: {ignore_mapped: true, bump_rearm_time: 0.5}
reflexes: {turn_angle_deg: 45}
planner: {bump_radius: 0.1, spread_learned: true, forbid_above: 50}
pictures: {vmaps: none, learning_curve: false}
