"""Snakemake rule plot_convergence: the convergence table of one preset as a figure (PNG, PDF)."""
import logging
from pathlib import Path

import pandas as pd

from sepipe.rendering.convergence_plot import convergence_figure
from sepipe.rendering.style import save

sm = snakemake  # noqa: F821  (injected by Snakemake)
logging.basicConfig(filename=sm.log[0], level=logging.INFO, force=True)
table = pd.read_csv(sm.input.csv)
paths = save(convergence_figure(table, sm.wildcards.preset), Path(sm.output.png).with_suffix(""))
logging.info("wrote %s", ", ".join(map(str, paths)))
