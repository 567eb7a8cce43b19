"""Report section "Convergence": the verdict on 'converges by N = 5'
(:func:`sepipe.analysis.verdicts.convergence_verdict`), the N-series and the FEM cross-check, worded by
``templates/convergence.md``."""
from __future__ import annotations

import numpy as np
import pandas as pd

from ...analysis import published as pub
from ...analysis.verdicts import CONVERGED_PCT, PRESETS, deviation
from ..labels import CONVERGENCE_QUANTITIES, SOURCE_NAMES, fem_name
from ..markdown import fmt, md_table
from .prose import fill, join

__all__ = ["convergence_markdown"]

T = "convergence"


def _verdict_table(verdict: pd.DataFrame) -> str:
    tol = f"{CONVERGED_PCT:g} %"
    rows = [[v["preset"], v["basis"], CONVERGENCE_QUANTITIES[v["quantity"]], fmt(v["first_n"], "{:g}"),
             fmt(v["sustained_n"], "{:g}"), fmt(v["within_n"], "{:g}"),
             f"{fem_name(v['target_source'], v['target_resolution'])}: {fmt(v['target'], '{:.4f}')}",
             fmt(v["gap_n5_pct"], "{:+.2f}"), fmt(v["gap_at_max_n_pct"], "{:+.2f}")] for _, v in verdict.iterrows()]
    return md_table(["preset", "basis", "quantity", f"N: first change < {tol}", f"N: every further change < {tol}",
                     f"N: within {tol} of FEM from here on", "FEM reference", f"N = {pub.CONVERGED_N} vs FEM %",
                     "N_max vs FEM %"], rows)


def _verdict_text(v, linear: pd.DataFrame) -> str:
    """The verdict paragraph for the thesis preset's first linear period ``v`` (a convergence_verdict row)."""
    fem = linear[linear["method"] == "fem"].sort_values("n")
    am = linear[linear["method"] == "assumed_modes"].sort_values("n")
    gaps = [{"n": int(r["n"]), "gap_pct": deviation(r["first_mode_period_h"], v["target"])} for _, r in am.iterrows()]
    fields = {**v.to_dict(), "tol_pct": CONVERGED_PCT, "converged_n": pub.CONVERGED_N,
              "target_is": fem_name(v["target_source"], v["target_resolution"]),
              "fem_elements": int(fem["n"].iloc[0]), "gaps": join(T, "gap", gaps, sep=", "),
              "fem_gap_pct": deviation(fem["first_mode_period_h"].iloc[0], fem["first_mode_period_h"].iloc[-1])
              if len(fem) > 1 else np.nan}
    within = fill(T, "within" if np.isfinite(v["within_n"]) else "within.never", **fields)
    return fill(T, "verdict", **fields, within=within)


def _legendre_text(verdict: pd.DataFrame) -> str:
    """The verdict paragraph for the Legendre basis (thesis preset: first period and station amplitude)."""
    v = verdict[(verdict["preset"] == "thesis") & (verdict["basis"] == "legendre")] if not verdict.empty else verdict
    rows = {r["quantity"]: r for _, r in v.iterrows()}
    if "first_mode_period_h" not in rows:
        return fill(T, "legendre.not_run")
    t1, a = rows["first_mode_period_h"], rows.get("station_amplitude_km")
    return fill(T, "legendre", tol_pct=CONVERGED_PCT, converged_n=pub.CONVERGED_N,
                t1_gap_n5_pct=t1["gap_n5_pct"], t1_gap_n5_abs_pct=abs(t1["gap_n5_pct"]),
                t1_within_n=t1["within_n"], t1_gap_max_pct=t1["gap_at_max_n_pct"],
                a_gap_n5_pct=np.nan if a is None else a["gap_n5_pct"],
                a_within_n=np.nan if a is None else a["within_n"], max_n=t1["max_n"])


def _runs_table(c: pd.DataFrame) -> str:
    rows = [[SOURCE_NAMES[r["source"]], int(r["resolution"]), fmt(r["first_mode_period_h"], "{:.4f}"),
             fmt(r["station_period_h"], "{:.4f}"), fmt(r["station_amplitude_km"], "{:.4g}"),
             fmt(r["change_first_mode_period_h_pct"], "{:.3f}"), fmt(r["change_station_amplitude_km_pct"], "{:.3f}"),
             fmt(r["gap_first_mode_period_h_pct"], "{:+.3f}")] for _, r in c.iterrows()]
    return md_table(["source", "N / elements", "T_1 (h)", "T dominant (h)", "A_s (km)", "T_1 change %",
                     "A_s change %", "T_1 vs FEM %"], rows)


def convergence_markdown(conv: pd.DataFrame, verdict: pd.DataFrame, linear: pd.DataFrame) -> str:
    """Verdict on 'converges by N = 5', the N-series and the FEM cross-check.

    Parameters
    ----------
    conv : pandas.DataFrame
        :func:`sepipe.analysis.verdicts.convergence_table`.
    verdict : pandas.DataFrame
        :func:`sepipe.analysis.verdicts.convergence_verdict` of ``conv``.
    linear : pandas.DataFrame
        :func:`sepipe.analysis.sensitivity.linear_periods`.

    Returns
    -------
    str
    """
    out = [_verdict_table(verdict)]
    notes = [f"- {v['preset']}: {v['note']}" for _, v in verdict.iterrows() if v["note"]]
    out.append(fill(T, "definitions") + ("\n\n" + "\n".join(notes) if notes else ""))
    thesis = verdict[(verdict["preset"] == "thesis") & (verdict["basis"] == "sine")] if not verdict.empty \
        else verdict
    t = thesis[thesis["quantity"] == "first_mode_period_h"] if len(thesis) else thesis
    lin = linear[np.isclose(linear["station_mass_t"], 200.0) & (linear["preset"] == "thesis")]
    if len(t) and len(lin):
        out.append(_verdict_text(t.iloc[0], lin))
    out.append(_legendre_text(verdict))
    if not conv.empty:
        for preset in PRESETS:
            c = conv[conv["preset"] == preset]
            if not c.empty:
                out.append(f"<details><summary>{fill(T, 'details', preset=preset)}</summary>\n\n"
                           + _runs_table(c) + "\n\n</details>")
    return "\n\n".join(out)
