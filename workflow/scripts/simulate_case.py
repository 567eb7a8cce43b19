"""Snakemake rule simulate_case: every sweep member of one case under one preset, then its catalog."""
import logging
from pathlib import Path

from sepipe.runner import run_case

sm = snakemake  # noqa: F821  (injected by Snakemake)
logging.basicConfig(filename=sm.log[0], level=logging.INFO, force=True)
outdir = Path(sm.output[0]).parent
overrides = [f"constants={sm.wildcards.preset}", f"case={sm.wildcards.case}", *sm.params.overrides]
paths = run_case(overrides, outdir)
logging.info("wrote %d runs to %s", len(paths), outdir)
