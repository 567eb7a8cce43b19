# Entry point of every run: the schema (base_config, sepipe/config.py), a constants preset and a case.
defaults:
  - base_config
  - constants: consistent
  - case: baseline
  - _self_

hydra:
  job:
    chdir: false
