# error: $FILE:4:3: robot.max_sped: unknown key (known keys: bumpers, mass, max_accel, max_speed, max_turn_accel_deg, max_turn_rate_deg, odometry_noise, radius, start, wheel_separation)
robot:
  start: [1.0, 1.0, 0]
  max_sped: 0.5
