"""Snakemake rule extract_metrics: periods and amplitudes (sepipe.analysis.metrics) of every run of one case."""
import logging
from pathlib import Path

import pandas as pd

from sepipe.analysis import catalog

sm = snakemake  # noqa: F821  (injected by Snakemake)
logging.basicConfig(filename=sm.log[0], level=logging.INFO, force=True)
runs = pd.read_csv(sm.input.runs)
df = pd.DataFrame([catalog.row(Path(p)) for p in runs["path"]])
catalog.write(df, sm.output.csv, f"sepipe metrics of {Path(sm.input.runs).parent}")
logging.info("%d runs -> %s", len(df), sm.output.csv)
