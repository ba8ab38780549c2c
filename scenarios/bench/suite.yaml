# The benchmark suite: every learning model on each scenario whose schedule changes over three weeks, 20
# seeds each on the office's and the corridor's, 10 on the real floor (docs/comparison.md gives the results
# and the wall time).
name: bench_suite
scenarios:
  - office_change.yaml
  - corridor_people.yaml
  - file: ../gdc_week.yaml        # the real floor, over three weeks
    set: [run.days=15, pictures.vmaps=none]
    seeds: {first: 1, count: 10}
models: [rescorla_wagner, rw_compound, pearce_hall, decay, permanent, frequency, fremen, none, oracle]
seeds: {first: 1, count: 20}
set: [pictures.learning_curve=false]
baseline: rescorla_wagner
