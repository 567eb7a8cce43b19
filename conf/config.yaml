# Entry point of every run: the schema (base_config, sepipe/pipeline/schema.py), a constants preset and a case.
defaults:
  - base_config
  - constants: consistent
  - case: baseline
  - _self_

hydra:
  job:
    chdir: false
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S}-${sepipe_pid:}
  sweep:
    dir: multirun/${now:%Y-%m-%d}/${now:%H-%M-%S}-${sepipe_pid:}
    subdir: ${hydra.job.num}
