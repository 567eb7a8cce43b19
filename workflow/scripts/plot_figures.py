"""Snakemake rule plot_figures: thesis Figures 4.1-4.14 of one preset (PNG and PDF).

The run shown in each figure is found by its sweep member label (sepipe.pipeline.runner.member_label), the same
name simulate_case gave the file.
"""
import logging
from pathlib import Path

import pandas as pd
import xarray as xr
import yaml

from sepipe import compose
from sepipe.pipeline.parameters import to_params
from sepipe.pipeline.runner import member_label
from sepipe.rendering.figures import FIGURES
from sepipe.rendering.style import save

sm = snakemake  # noqa: F821  (injected by Snakemake)
logging.basicConfig(filename=sm.log[0], level=logging.INFO, force=True)
preset = sm.wildcards.preset
runs = {Path(f).parent.name: pd.read_csv(f).set_index("label")["path"] for f in sm.input.runs}
sweep_keys = {Path(f).stem: (yaml.safe_load(Path(f).read_text()).get("sweep") or {}).get("key")
              for f in sm.input.cases}
params = to_params(compose([f"constants={preset}"]))
outdir = Path(sm.params.outdir)

for fig_id in sm.params.figures:
    spec = FIGURES[fig_id]
    if spec.case is None:
        fig = spec.draw(params, preset, spec.caption)
        source = "parameters"
    else:
        key = sweep_keys[spec.case]
        label = member_label(key, spec.value) if key and spec.value is not None else "run"
        path = runs[spec.case][label]  # KeyError if simulate_case did not write this member
        fig = spec.draw(xr.load_dataset(path, engine="netcdf4"), preset, spec.caption)
        source = str(path)
    written = save(fig, outdir / f"fig_{fig_id}")
    logging.info("fig %s from %s -> %s", fig_id, source, ", ".join(map(str, written)))
