"""Snakemake rule collect_catalog: one table of every run of the reproduction."""
from pathlib import Path

from sepipe.catalog import collect

sm = snakemake  # noqa: F821
df = collect(Path("data/runs"), Path(sm.output[0]))
Path(sm.log[0]).write_text(f"{len(df)} runs\n")
