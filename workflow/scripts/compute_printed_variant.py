"""Snakemake rule compute_printed_variant: the printed equations (literal upper index) vs the published tables."""
import time
from pathlib import Path

from sepipe.forensics import forensic_table
from sepipe.pipeline.files import atomic_output

sm = snakemake  # noqa: F821  (injected by Snakemake)
t0 = time.time()
df = forensic_table()
with atomic_output(sm.output.variant) as tmp:  # an interrupted rule leaves no partial CSV
    df.to_csv(tmp, index=False)
Path(sm.log[0]).write_text(f"forensic table: {len(df)} rows, {time.time() - t0:.0f} s\n")
