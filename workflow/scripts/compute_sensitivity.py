"""Snakemake rule compute_sensitivity: one-at-a-time sensitivity of the thesis baseline and the report's checks.

Writes data/report/{sensitivity,attribution,design_checks,linear_periods}.csv (see sepipe.analysis.sensitivity).
By hand: run it through Snakemake (`snakemake -j1 data/report/sensitivity.csv`).
"""
import logging
import time
from pathlib import Path

from sepipe.analysis import sensitivity

sm = snakemake  # noqa: F821  (injected by Snakemake)
logging.basicConfig(filename=sm.log[0], level=logging.INFO, force=True)
extra = list(sm.params.overrides)
frames = {
    "sensitivity": lambda: sensitivity.sensitivity_table(extra=extra),
    "attribution": lambda: sensitivity.attribution_table(extra=extra),
    "design_checks": sensitivity.design_table,
    "linear_periods": sensitivity.linear_periods,
}
for name, compute in frames.items():
    t0 = time.perf_counter()
    df = compute()
    path = Path(sm.output[name])
    path.parent.mkdir(parents=True, exist_ok=True)
    df.to_csv(path, index=False)
    logging.info("%s: %d rows in %.1f s -> %s", name, len(df), time.perf_counter() - t0, path)
