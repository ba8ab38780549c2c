# error: $FILE:5:15: conditioning.event_pose: must be tick or sensed, not 'delayed'
robot:
  start: [1.0, 1.0, 0]
conditioning:
  event_pose: delayed
