"""Snakemake rule compute_convergence: both bases in N against FEM (simulated runs and linear modes)."""
import logging
from pathlib import Path

import pandas as pd

from sepipe.analysis import convergence as cv
from sepipe.rendering.convergence_text import summary_notes
from sepipe.rendering.markdown import markdown

sm = snakemake  # noqa: F821  (injected by Snakemake)
logging.basicConfig(filename=sm.log[0], level=logging.INFO, force=True)
preset = sm.wildcards.preset
am = pd.read_csv(sm.input.convergence)
legendre = pd.read_csv(sm.input.convergence_legendre)
fem = pd.read_csv(sm.input.convergence_fem)
# linear modes: every basis at the N of the simulated sweep, the FEM beside them on as many elements per
# segment (>= 2) and on the fine reference meshes
n_values = sorted(int(n) for n in am["n_modes"])
linear = cv.linear_sweep([f"constants={preset}", "case=convergence_fem", *sm.params.overrides], n_values,
                         [n for n in n_values if n >= 2] + list(sm.params.fem_modes_elements))
logging.info("linear modes:\n%s", linear.to_string())
table = cv.convergence_table(am, fem, legendre_runs=legendre, linear=linear)
summary = cv.summary(table, sm.params.tol_pct)
logging.info("summary:\n%s", summary.to_string())
table.to_csv(sm.output.csv, index=False)
summary.to_csv(sm.output.summary, index=False)
caption = (f"Convergence of the assumed modes (sine and Legendre bases) in N against linear FEM, m_s = 200 t "
           f"from rest. Preset: {preset}. Thesis 4.1: converges by N = 5.")
Path(sm.output.md).write_text(markdown(table, caption, summary_notes(summary, table))
                              + "\n" + markdown(summary, "Smallest converged N per series and quantity."))
