"""Snakemake rule compute_climber_balance: counterweight increment per climber position, elastic vs eq. 4.6."""
import logging

import numpy as np

from sepipe.analysis import climber_balance
from sepipe.rendering.report.plots import plot_climber_balance

sm = snakemake  # noqa: F821  (injected by Snakemake)
logging.basicConfig(filename=sm.log[0], level=logging.INFO, force=True)
# 1000 km steps of the unstretched coordinate, lower and upper ribbon, consistent preset (exact equilibrium);
# FEM with 500 elements: the converged static response (N = 5 assumed modes are 17 % off at 2000 km)
df = climber_balance.balance_table(["constants=consistent", *sm.params.overrides, "model.method=fem",
                                   "model.n_elements=500"], np.arange(1000.0, 96001.0, 1000.0))
df.to_csv(sm.output.csv, index=False)
plot_climber_balance(df, sm.output.png)
logging.info("%d positions", len(df))
