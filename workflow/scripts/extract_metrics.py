"""Snakemake rules extract_metrics, extract_convergence_metrics, extract_study_metrics (rules/simulate.smk):
periods and amplitudes (sepipe.analysis.metrics) of every run of each case, one table per case. Input ``runs``
(the cases' runs.csv) and output ``csv`` (their data/metrics/{preset}/{case}.csv, with the NetCDF beside) are in
the same order. One job for many cases: the interpreter start-up and imports are paid once."""
import logging
import time
from pathlib import Path

import pandas as pd

from sepipe.analysis import catalog

sm = snakemake  # noqa: F821  (injected by Snakemake)
logging.basicConfig(filename=sm.log[0], level=logging.INFO, force=True)
if len(sm.input.runs) != len(sm.output.csv):
    raise ValueError(f"extract_metrics: {len(sm.input.runs)} runs.csv for {len(sm.output.csv)} metrics tables")
for runs_csv, out in zip(sm.input.runs, sm.output.csv):
    t0 = time.perf_counter()
    runs = pd.read_csv(runs_csv)
    df = pd.DataFrame([catalog.row(Path(p)) for p in runs["path"]])
    catalog.write(df, out, f"sepipe metrics of {Path(runs_csv).parent}")
    logging.info("%d runs -> %s (%.1f s)", len(df), out, time.perf_counter() - t0)
