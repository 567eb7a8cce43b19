"""Snakemake rule collect_catalog: one table of every run of the reproduction.

Concatenates the per-case metrics of extract_metrics instead of re-reading every NetCDF.
"""
from pathlib import Path

import pandas as pd

from sepipe.analysis import catalog

sm = snakemake  # noqa: F821  (injected by Snakemake)
df = pd.concat([pd.read_csv(p) for p in sm.input], ignore_index=True).sort_values("path", ignore_index=True)
catalog.write(df, sm.output[0], "sepipe run catalog of data/runs")
Path(sm.log[0]).write_text(f"{len(df)} runs from {len(sm.input)} case catalogs\n")
