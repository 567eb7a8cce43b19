"""Snakemake rule plot_convergence: the convergence table of one preset as a figure (PNG, PDF)."""
import logging
from pathlib import Path

import pandas as pd

from sepipe.rendering import figures as plotting

sm = snakemake  # noqa: F821  (injected by Snakemake)
logging.basicConfig(filename=sm.log[0], level=logging.INFO, force=True)
table = pd.read_csv(sm.input.csv)
paths = plotting.save(plotting.convergence(table, sm.wildcards.preset), Path(sm.output.png).with_suffix(""))
logging.info("wrote %s", ", ".join(map(str, paths)))
