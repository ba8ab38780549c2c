# error: $FILE:6:19: learning.rescorla_wagner.refractory_s: must be in [0, 604800], not -1
robot:
  start: [1.0, 1.0, 0]
learning:
  rescorla_wagner:
    refractory_s: -1
