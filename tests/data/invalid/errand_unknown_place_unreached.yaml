# error: $FILE:9:19: missions.errands[0].to[1]: unknown place 'kitchen' (places: goal)
# The list's second place is never visited with one time, but a misspelt name is told all the same.
robot:
  start: [1.0, 1.0, 0]
places:
  goal: [2.0, 2.0, 0]
missions:
  errands:
    - {to: [goal, kitchen], at: ["09:00"]}
