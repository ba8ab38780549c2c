name: office_models            # the output folder's name; default the file's name
scenarios:                     # relative to this file
  - ../office_week.yaml
  - file: ../gdc_week.yaml
    set: [run.days=15]         # for this scenario's runs
    seeds: [1, 2]              # its own seeds instead of the comparison's
models:                        # a learning.model name, or a variant with a name of its own
  - rescorla_wagner
  - {name: decay_1h, model: decay, set: [learning.decay.time_s=3600]}
  - oracle
seeds: [1, 2, 3]               # or {first: 1, count: 20}
set: [pictures.vmaps=none]     # for every run, before the scenario's and the model's
baseline: rescorla_wagner      # what the tests compare with; default the first model
