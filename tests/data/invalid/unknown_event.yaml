# error: $FILE:5:10: conditioning.beta.hit_back: unknown event (known: hit_left, hit_front, hit_right, approach, approached, danger)
robot:
  start: [1.0, 1.0, 0]
conditioning:
  beta: {hit_back: 0.3}
