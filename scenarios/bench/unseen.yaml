# The scenario written last (unseen_room.yaml), run once with every model as fixed for the suite: no model
# was tuned on it. docs/comparison.md reports it as it came.
name: bench_unseen
scenarios: [unseen_room.yaml]
models: [rescorla_wagner, rw_compound, pearce_hall, decay, permanent, frequency, fremen, none, oracle]
seeds: {first: 1, count: 20}
set: [pictures.learning_curve=false]
baseline: rescorla_wagner
