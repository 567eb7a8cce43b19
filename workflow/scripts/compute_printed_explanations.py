"""Snakemake rule compute_printed_explanations: the competing stiff-upper-ribbon explanations of the published
tables (sepipe.forensics.explanations), tidy table and per-explanation scores.

The pipeline's ``overrides`` (a tiny DAG test shrinks the runs with them) set N, the run length and the output
step; the full pipeline has none (N = 5, 24 h, 2 min: about 90 s on one core).
"""
import time
from pathlib import Path

import sepipe
from sepipe.forensics.explanations import N_VALUES, explanation_scores, explanation_table
from sepipe.pipeline.files import atomic_output

sm = snakemake  # noqa: F821  (injected by Snakemake)
overrides = list(sm.params.get("overrides", []) or [])
t0 = time.time()
if overrides:  # reduced runs: N, duration and output step of the composed thesis config
    cfg = sepipe.compose(["constants=thesis", *overrides])
    kw = dict(n_modes=cfg.model.n_modes, n_values=(cfg.model.n_modes, cfg.model.n_modes + 1),
              duration_h=cfg.sim.duration_h, output_step_min=cfg.sim.output_step_min)
else:
    kw = dict(n_values=N_VALUES)
table = explanation_table(**kw)
scores = explanation_scores(table)
with atomic_output(sm.output.explanations) as tmp_table, atomic_output(sm.output.scores) as tmp_scores:
    table.to_csv(tmp_table, index=False)
    scores.to_csv(tmp_scores, index=False)
Path(sm.log[0]).write_text(f"explanations: {len(table)} rows, {len(scores)} explanations, "
                           f"{time.time() - t0:.0f} s ({kw})\n")
