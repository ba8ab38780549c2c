# error: $FILE:4:1: robt: unknown key (known keys: conditioning, follower, interpreter, learning, missions, name, outputs, pictures, places, planner, reflexes, robot, run, seed, sensors, time_step, world)
robot:
  start: [1.0, 1.0, 0]
robt:
  radius: 0.2
