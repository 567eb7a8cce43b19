"""Snakemake rule compute_climber_balance: counterweight increment per climber position, elastic vs eq. 4.6."""
import logging

import numpy as np

from sepipe.analysis import climber_balance
from sepipe.rendering.report.plots import plot_climber_balance

sm = snakemake  # noqa: F821  (injected by Snakemake)
logging.basicConfig(filename=sm.log[0], level=logging.INFO, force=True)
# workflow/pipeline.yaml, analysis.climber_balance: positions along the unstretched coordinate (lower and upper
# ribbon), the preset (consistent: exact equilibrium) and the FEM mesh of the converged static response
# (N = 5 assumed modes are 17 % off at 2000 km)
bal = sm.params.balance
start, stop, step = bal["positions_km"]
df = climber_balance.balance_table([f"constants={bal['preset']}", *sm.params.overrides, "model.method=fem",
                                    f"model.n_elements={bal['n_elements']}"], np.arange(start, stop + 0.5 * step, step))
df.to_csv(sm.output.csv, index=False)
plot_climber_balance(df, sm.output.png)
logging.info("%d positions", len(df))
