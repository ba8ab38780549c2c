# Experiment 2 of the thesis (5.2.2, Figs 5.5-5.9): a box at the entrance of a corridor 1.32 m wide,
# next to the wall, standing for a person who appears at a corner. The box moves each time the robot is back
# at the start: three trials in the same hour. Units: metres, seconds, headings in degrees.
name: corridor
seed: 1
run:
  start: {weekday: Mon, time: "10:00"}
  days: 1

world:
  # A hall (0..4 x 0..2.05) south of a wall 0.48 m thick, a doorway through it from x 1.29 to 2.61, and a
  # cross corridor (2.53..3.8) north of it with a goal at each end.
  walls:
    - [[0.0, 0.0], [4.0, 0.0]]
    - [[4.0, 0.0], [4.0, 3.8]]
    - [[4.0, 3.8], [0.0, 3.8]]
    - [[0.0, 3.8], [0.0, 0.0]]
  obstacles:
    - [[0.0, 2.05], [1.29, 2.05], [1.29, 2.53], [0.0, 2.53]]
    - [[2.61, 2.05], [4.0, 2.05], [4.0, 2.53], [2.61, 2.53]]
  boxes:
    - name: person at the corner
      size: [0.32, 0.48]            # 0.48 x 0.32 m, its narrow side across the doorway: a quarter of it
      placements:
        - [1.45, 2.29, 0]           # trial 1: beside the left wall
        - [2.47, 2.29, 0]           # trial 2: beside the right wall
        - [1.95, 2.29, 0]           # trial 3: in the middle
      advance_on: back_at_start

# The thesis's experiments sensed with the bumpers only (the Kinect's events came later).
interpreter:
  approach_events: false
  approached_events: false

robot:
  start: [1.95, 0.6, 90]

places:
  start: [1.95, 0.6, 90]
  left_goal: [0.6, 3.2, 180]
  right_goal: [3.4, 3.2, 0]

conditioning:
  grid: {origin: [0.0, 0.0], cell_size: 0.4}

# Steps 1 to 11 of Fig 5.6: the goal on the left, back to the start, the goal on the right, back, the goal on
# the left, back. Each return to the start moves the box to its next trial position. The thesis drove them by
# hand: the shortest way, close to the corners, and through the cells of smallest V where those hold V.
missions:
  dock: start
  route:
    start: "10:00"
    driver: thesis
    steps:
      - {to: left_goal}                          # steps 1-2
      - {to: start, trigger: back_at_start}      # steps 3-4
      - {to: right_goal}                         # steps 5-6
      - {to: start, trigger: back_at_start}      # steps 7-8
      - {to: left_goal}                          # steps 9-10
      - {to: start}                              # step 11
