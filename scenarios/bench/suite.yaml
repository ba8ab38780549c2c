# The benchmark suite: every learning model on each scenario whose schedule changes over three weeks, five
# seeds each (docs/evaluation.md, "The benchmark suite"). `groundhog compare scenarios/bench/suite.yaml -j 2`
# takes about a quarter of an hour on two cores.
name: bench_suite
scenarios:
  - office_change.yaml
  - corridor_people.yaml
  - file: ../gdc_week.yaml        # the real floor, over three weeks
    set: [run.days=15, pictures.vmaps=none]
models: [rescorla_wagner, rw_compound, pearce_hall, decay, permanent, frequency, fremen, none, oracle]
seeds: {first: 1, count: 5}
set: [pictures.learning_curve=false]
baseline: rescorla_wagner
