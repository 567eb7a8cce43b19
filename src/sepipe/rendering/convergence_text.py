"""Plain-language notes under the pipeline's convergence table (``data/tables/{preset}/convergence.md``)."""
from __future__ import annotations

import math

import pandas as pd

from ..analysis.convergence import SIMULATED, mode_lock_note
from ..analysis.tables import NOISE_KM

__all__ = ["summary_notes"]


def summary_notes(summary: pd.DataFrame, table: pd.DataFrame | None = None) -> list[str]:
    """Plain-language lines for the Markdown table (plus :func:`mode_lock_note` when ``table`` is given)."""
    notes = []
    for r in summary.itertuples(index=False):
        name = f"{getattr(r, 'source', SIMULATED['sine'])}, {r.quantity}"
        if math.isnan(r.gap_at_max_n_pct) and math.isnan(r.first_n):
            notes.append(f"{name}: n/a (the station is at rest in these runs).")
            continue
        tol = f"{r.tol_pct:g} %"
        if math.isnan(r.first_n):
            text = f"{name}: the change vs N-1 never falls below {tol} up to N = {r.max_n:.0f}"
        else:
            text = (f"{name}: first below {tol} vs N-1 at N = {r.first_n:.0f} (gap to FEM "
                    f"{r.gap_at_first_n_pct:+.3f} %)")
            text += ("; it stays below for every larger N only from N = "
                     f"{r.sustained_n:.0f}" if not math.isnan(r.sustained_n) else "; it does not stay below")
        text += f"; gap to FEM at N = {r.max_n:.0f}: {r.gap_at_max_n_pct:+.3f} %"
        notes.append(text + (f", within {tol} of it from N = {r.within_n:.0f}." if not math.isnan(r.within_n)
                             else "."))
    lock = mode_lock_note(table) if table is not None else None
    if lock:
        notes.append(lock)
    notes.append(f"Runs at rest (station amplitude < {NOISE_KM:g} km, exact equilibrium) have no period or "
                 "amplitude: n/a.")
    return notes
