# A small map_server map and a replayed recording, both found relative to tests/data/invalid.
name: small_map
seed: 3
run:
  start: {weekday: Wed, time: "09:15:30", day: 3}
  days: 2
world:
  map: ../maps/grey_comments.yaml
  boxes:
    - size: [0.3, 0.2]
      placements: [~, [0.4, 0.4, 45]]
      advance_on: back_at_start
      window: {days: [Mon, Wed], from: "08:00", to: "12:00"}
  hazards:
    - polygon: [[0.1, 0.1], [0.3, 0.1], [0.3, 0.3]]
  crowds:
    - route: [[0.0, 0.0], [0.5, 0.5]]
      per_minute: 2
      window: {from: "09:00", to: "10:00"}
  replays:
    - file: ../crowds/valid_tabs.txt
      frame_step: 10
      frame_period: 0.4
      scale: 0.5
      rotation_deg: 30
      region: {min: [0, 0], max: [1, 1]}
robot:
  start: [0.2, 0.2, 0]
  radius: 0.1
  odometry_noise: {translation: 0.01, rotation: 0.02}
  bumpers: {front_half_width_deg: 20, side_limit_deg: 90}
sensors:
  depth: {fov_deg: 57, rays: 20, min_range: 0.5, max_range: 4, rate: 10, mount: [0.1, 0]}
interpreter: {approach_events: true, consecutive_scans: 3}
reflexes: {timeout: 2}
places:
  dock: [0.2, 0.2, 0]
  corner: [0.4, 0.4, 90]
missions:
  timeout: 60
  errands:
    - {to: corner, at: ["09:30", "11:00"]}
    - {to: [corner, dock], every_minutes: 30, from: "13:00", until: "15:00"}
planner: {resolution: 0.05, inflation_margin: 0.02, v_weight: 2}
follower: {lookahead: 0.3, goal_tolerance: 0.05}
conditioning:
  keying: weekday_hour
  beta: {hit_left: 0.2, danger: 0.5}
  angle_deg: {hit_left: 40}
  grid: {cell_size: 0.2}
pictures: {vmaps: none, hours: [9, 12], learning_curve: false}
