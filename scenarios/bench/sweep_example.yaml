# The docs' sweep (docs/sweeps.md): the thesis's rule and the decaying one, at three learning rates and
# three weights of V in the planner, on the office week, ten seeds each: 2 x 3 x 3 x 10 = 180 runs.
name: alpha_weight             # the output folder's name; default the file's name
scenarios: [../office_week.yaml]
models:
  - rescorla_wagner
  - {name: decay_1h, model: decay, set: [learning.decay.time_s=3600]}
grid:                          # every model at every point; the last axis varies fastest
  - key: conditioning.alpha    # a scenario key, as --set takes it
    values: [0.25, 0.5, 1]
  - key: planner.v_weight
    range: {from: 2, to: 8, step: 3}   # both ends included: 2, 5, 8
seeds: {first: 1, count: 10}
set: [pictures.vmaps=none, pictures.learning_curve=false]
slurm:                         # for --emit slurm; every key optional
  limit: 20                    # array tasks at once (--array=0-179%20)
  sbatch: [--partition=short]  # your own #SBATCH lines: partition, account, QOS
  # time_minutes: 10           # a task's --time; default measured
  # memory_mib: 512            # a task's --mem; default measured
