# Experiment 1 of the thesis (5.2.1): three trials to one goal. Trial 1 meets no obstacle; in trial 2 an
# obstacle (a foot) stands on the path, is hit, backed off from and planned around; trial 3 leaves out the
# cell of the hit. Units: metres, seconds, headings in degrees.
name: experiment1
seed: 1
run:
  start: {weekday: Mon, time: "14:00"}
  days: 1

world:
  walls:
    - [[0.0, 0.0], [4.8, 0.0]]
    - [[4.8, 0.0], [4.8, 3.2]]
    - [[4.8, 3.2], [0.0, 3.2]]
    - [[0.0, 3.2], [0.0, 0.0]]
  boxes:
    - name: foot
      size: [0.28, 0.12]            # about a shoe, across the path
      placements:
        - ~                         # trial 1: nothing on the way
        - [2.6, 1.8, 90]            # trial 2: on the straight path, inside one cell
        - [2.6, 1.8, 90]            # trial 3: still there
      advance_on: back_at_start

# The thesis's experiments sensed with the bumpers only (the Kinect's events came later).
interpreter:
  approach_events: false
  approached_events: false

robot:
  start: [0.6, 1.8, 0]

places:
  start: [0.6, 1.8, 0]
  goal: [4.2, 1.8, 0]

conditioning:
  grid: {origin: [0.0, 0.0], cell_size: 0.4}

# Three trials to the goal, back to the start between them; the obstacle is placed after the first return.
missions:
  dock: start
  route:
    start: "14:00"
    steps:
      - {to: goal}                               # trial 1
      - {to: start, trigger: back_at_start}
      - {to: goal}                               # trial 2
      - {to: start, trigger: back_at_start}
      - {to: goal}                               # trial 3
