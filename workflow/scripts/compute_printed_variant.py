"""Snakemake rule compute_printed_variant: the printed equations (literal upper index) vs the published tables."""
from pathlib import Path

from sepipe.forensics import forensic_table

sm = snakemake  # noqa: F821  (injected by Snakemake)
df = forensic_table()
out = Path(sm.output[0])
tmp = out.with_name(f".{out.name}.tmp")
df.to_csv(tmp, index=False)
tmp.replace(out)
Path(sm.log[0]).write_text(f"{len(df)} rows\n")
