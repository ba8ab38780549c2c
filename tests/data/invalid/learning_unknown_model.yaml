# error: $FILE:5:10: learning.model: unknown model 'hebbian' (expected one of rescorla_wagner, rw_compound, pearce_hall, decay, permanent, frequency, fremen, none, oracle)
robot:
  start: [1.0, 1.0, 0]
learning:
  model: hebbian
