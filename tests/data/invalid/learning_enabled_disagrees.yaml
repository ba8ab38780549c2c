# error: $FILE:7:12: conditioning.enabled: says false but learning.model is oracle: conditioning.enabled: false is the old name of learning.model: none; keep one
robot:
  start: [1.0, 1.0, 0]
learning:
  model: oracle
conditioning:
  enabled: false
