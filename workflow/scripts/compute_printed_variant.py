"""Snakemake rule compute_printed_variant: the printed equations (literal upper index) vs the published tables,
and the competing stiff-upper-ribbon explanations on the same tables (sepipe.forensics.explanations).

The pipeline's ``overrides`` (a tiny DAG test shrinks the runs with them) set N, the run length and the output
step of the explanations; the full pipeline has none (N = 5, 24 h, 2 min: about 90 s on one core).
"""
import time
from pathlib import Path

import pandas as pd

import sepipe
from sepipe.forensics import forensic_table
from sepipe.forensics.explanations import N_VALUES, explanation_scores, explanation_table

sm = snakemake  # noqa: F821  (injected by Snakemake)


def write(df: pd.DataFrame, path: str) -> None:
    """``df`` to ``path`` through a temporary file, so that an interrupted rule leaves no partial CSV."""
    out = Path(path)
    tmp = out.with_name(f".{out.name}.tmp")
    df.to_csv(tmp, index=False)
    tmp.replace(out)


overrides = list(sm.params.get("overrides", []) or [])
t0 = time.time()
df = forensic_table()
t1 = time.time()
if overrides:  # reduced runs: N, duration and output step of the composed thesis config
    cfg = sepipe.compose(["constants=thesis", *overrides])
    kw = dict(n_modes=cfg.model.n_modes, n_values=(cfg.model.n_modes, cfg.model.n_modes + 1),
              duration_h=cfg.sim.duration_h, output_step_min=cfg.sim.output_step_min)
else:
    kw = dict(n_values=N_VALUES)
table = explanation_table(**kw)
scores = explanation_scores(table)
write(df, sm.output.variant)
write(table, sm.output.explanations)
write(scores, sm.output.scores)
Path(sm.log[0]).write_text(f"forensic table: {len(df)} rows, {t1 - t0:.0f} s\n"
                           f"explanations: {len(table)} rows, {len(scores)} explanations, {time.time() - t1:.0f} s"
                           f" ({kw})\n")
