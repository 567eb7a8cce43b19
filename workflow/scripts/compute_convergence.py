"""Snakemake rule compute_convergence: assumed modes in N against FEM (simulated and linear modes)."""
import logging
from pathlib import Path

import pandas as pd

from sepipe.analysis import convergence as cv
from sepipe.rendering.markdown import markdown

sm = snakemake  # noqa: F821  (injected by Snakemake)
logging.basicConfig(filename=sm.log[0], level=logging.INFO, force=True)
preset = sm.wildcards.preset
am = pd.read_csv(sm.input.convergence)
fem = pd.read_csv(sm.input.convergence_fem)
fem_modes = cv.fem_linear_modes([f"constants={preset}", "case=convergence_fem", *sm.params.overrides],
                                list(sm.params.fem_modes_elements))
logging.info("FEM linear modes:\n%s", fem_modes.to_string())
table = cv.convergence_table(am, fem, fem_modes)
summary = cv.converged_n(table, sm.params.tol_pct)
logging.info("summary:\n%s", summary.to_string())
table.to_csv(sm.output.csv, index=False)
summary.to_csv(sm.output.summary, index=False)
caption = (f"Convergence of the assumed modes in N against linear FEM, m_s = 200 t from rest. Preset: {preset}. "
           f"Thesis 4.1: converges by N = 5.")
Path(sm.output.md).write_text(markdown(table, caption, cv.summary_notes(summary, table))
                              + "\n" + markdown(summary, "Smallest converged N per quantity."))
