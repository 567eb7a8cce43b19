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
    # a job's folder says which run it holds: 0-station.mass_t=50, 1-station.mass_t=100 (schema.sweep_subdir)
    subdir: ${sepipe_subdir:${hydra.job.num},${hydra.job.override_dirname}}
