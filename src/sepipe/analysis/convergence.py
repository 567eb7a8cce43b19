"""Convergence of the assumed modes in N against the linear finite elements (thesis 4.1: "converges by N = 5").

Three sources side by side, m_s = 200 t from rest: the simulated assumed-modes runs (N = 1..20), the
simulated FEM runs (case ``convergence_fem``) and FEM linear modes only, on finer meshes (500 and 3000
elements), which need no time integration. Quantities: the first linear period (h), the station period
(dominant sinusoid of u_1H, h) and the station amplitude (half peak-to-peak of u_1H, km).
"""
from __future__ import annotations

import math

import numpy as np
import pandas as pd

from .tables import NOISE_KM, at_rest

QUANTITIES = ("first_mode_period_h", "station_period_h", "station_amplitude_km")
TOL_PCT = 0.1  # "converged": the change from N-1 to N is below 0.1 %


def fem_linear_modes(base_overrides: list[str], n_elements: list[int]) -> pd.DataFrame:
    """First and second linear period (h) of the FEM model on each mesh, via :func:`sepipe.modes`."""
    from .. import compose, modes

    rows = []
    for n in n_elements:
        ds = modes(compose([*base_overrides, "model.method=fem", f"model.n_elements={int(n)}"]))
        rows.append({"n_elements": int(n), "first_mode_period_h": float(ds["period"].values[0]),
                     "second_mode_period_h": float(ds["period"].values[1])})
    return pd.DataFrame(rows)


def _mask_noise(df: pd.DataFrame) -> pd.DataFrame:
    """Station period and amplitudes of runs at rest (< NOISE_KM, exact equilibrium) are NaN."""
    df = df.copy()
    cols = ["station_period_h", "station_amplitude_km", "counterweight_amplitude_km"]
    df.loc[at_rest(df["station_amplitude_km"]), cols] = np.nan
    return df


def relative_change_pct(values) -> np.ndarray:
    """100 |x_k / x_{k-1} - 1| (%), NaN for the first entry."""
    x = np.asarray(values, dtype=float)
    out = np.full(x.shape, np.nan)
    with np.errstate(divide="ignore", invalid="ignore"):
        out[1:] = 100.0 * np.abs(x[1:] / x[:-1] - 1.0)
    return out


def convergence_table(am_runs: pd.DataFrame, fem_runs: pd.DataFrame, fem_modes: pd.DataFrame) -> pd.DataFrame:
    """One row per (source, resolution): the quantities, their change vs the previous resolution (%) and
    the gap to the finest FEM (%): simulated quantities against the finest simulated FEM, the first period
    against the finest FEM linear modes."""
    keep = ["n_modes", "n_elements", *QUANTITIES, "counterweight_amplitude_km"]
    am = _mask_noise(am_runs[keep].sort_values("n_modes"))
    am.insert(0, "source", "assumed_modes_simulated")
    am["resolution"] = am["n_modes"]
    fe = _mask_noise(fem_runs[keep].sort_values("n_elements"))
    fe.insert(0, "source", "fem_simulated")
    fe["resolution"] = fe["n_elements"]
    fe["n_modes"] = np.nan
    fm = fem_modes.sort_values("n_elements")[["n_elements", "first_mode_period_h"]].copy()
    fm.insert(0, "source", "fem_linear_modes")
    fm["resolution"] = fm["n_elements"]
    parts = []
    for part in (am, fe, fm):
        for q in QUANTITIES:
            if q in part:
                part[f"change_{q}_pct"] = relative_change_pct(part[q])
        parts.append(part)
    df = pd.concat(parts, ignore_index=True)
    df = df[["source", "resolution", *QUANTITIES, "counterweight_amplitude_km",
             *[f"change_{q}_pct" for q in QUANTITIES]]]
    ref = reference(df)
    for q in QUANTITIES:
        with np.errstate(divide="ignore", invalid="ignore"):
            df[f"gap_{q}_pct"] = 100.0 * (df[q] / ref[q] - 1.0)
    return df


def reference_row(df: pd.DataFrame, q: str) -> pd.Series | None:
    """The row holding the finest FEM value of ``q`` (linear modes for the first period, else simulated FEM;
    the row's ``source`` and ``resolution`` say which), None if there is none."""
    for source in (("fem_linear_modes", "fem_simulated") if q == "first_mode_period_h" else ("fem_simulated",)):
        sub = df[(df["source"] == source) & df[q].notna()]
        if len(sub):
            return sub.sort_values("resolution").iloc[-1]
    return None


def reference(df: pd.DataFrame) -> dict[str, float]:
    """Finest FEM value of each quantity (:func:`reference_row`), NaN if there is none."""
    rows = {q: reference_row(df, q) for q in QUANTITIES}
    return {q: math.nan if r is None else float(r[q]) for q, r in rows.items()}


def _sustained(ok: np.ndarray) -> int | None:
    """Index of the first of the trailing run of True in ``ok`` (None if its last entry is False)."""
    if not ok.size or not ok[-1]:
        return None
    k = ok.size - 1
    while k > 0 and ok[k - 1]:
        k -= 1
    return k


def converged_n(df: pd.DataFrame, tol_pct: float = TOL_PCT) -> pd.DataFrame:
    """Per quantity, with "change" the relative change of the value from N-1 to N (%):

    * ``first_n``: the first N whose change is below ``tol_pct`` (a single small step);
    * ``sustained_n``: the smallest N from which the change stays below ``tol_pct`` for every further N
      (the change from N-1 to N and all later ones; NaN if the last change is not below);
    * ``within_n``: the smallest N from which the gap to the finest FEM (:func:`reference`) stays below
      ``tol_pct`` (NaN if the largest N is not within it);

    and the gap to the finest FEM (%) at ``first_n``, ``sustained_n`` and the largest N (NaN for the station
    period when :func:`mode_lock_note` finds that FEM's fit took the other mode). This is the one
    definition of "converged in N" of the pipeline table and of the reproduction report.
    """
    am = df[df["source"] == "assumed_modes_simulated"].sort_values("resolution")
    n = am["resolution"].to_numpy(dtype=float)
    mode_lock = mode_lock_note(df) is not None
    rows = []
    for q in QUANTITIES:
        ch = am[f"change_{q}_pct"].to_numpy(dtype=float)
        ok = ch < tol_pct  # NaN compares False
        first = n[np.argmax(ok)] if ok.any() else math.nan
        k = _sustained(ok)
        sustained = math.nan if k is None else n[k]
        gap = am[f"gap_{q}_pct"].to_numpy(dtype=float)
        if q == "station_period_h" and mode_lock:  # FEM's fit took the other mode: no meaningful gap
            gap = np.full_like(gap, math.nan)
        k = _sustained(np.abs(gap) < tol_pct)
        within = math.nan if k is None else n[k]

        def gap_at(m):
            return float(gap[n == m][0]) if not math.isnan(m) else math.nan

        rows.append({"quantity": q, "tol_pct": tol_pct, "first_n": first, "sustained_n": sustained,
                     "within_n": within, "gap_at_first_n_pct": gap_at(first),
                     "gap_at_sustained_n_pct": gap_at(sustained), "max_n": n[-1] if n.size else math.nan,
                     "gap_at_max_n_pct": float(gap[-1]) if n.size else math.nan})
    return pd.DataFrame(rows)


def mode_lock_note(df: pd.DataFrame) -> str | None:
    """A warning when the station period of the finest assumed modes and the finest FEM run are different
    modes (ratio > 1.5): the best-fit sinusoid locks onto whichever of modes 1 and 2 is larger in u_1H."""
    ref = reference(df)
    am = df[(df["source"] == "assumed_modes_simulated") & df["station_period_h"].notna()]
    if not len(am) or math.isnan(ref["station_period_h"]):
        return None
    t_am = float(am.sort_values("resolution")["station_period_h"].iloc[-1])
    ratio = max(t_am, ref["station_period_h"]) / min(t_am, ref["station_period_h"])
    if ratio <= 1.5:
        return None
    return (f"station_period_h: the finest assumed modes give {t_am:.3f} h, the finest FEM run "
            f"{ref['station_period_h']:.3f} h: different modes (modes 1 and 2 have similar amplitude in u_1H, "
            "and the best-fit sinusoid takes the larger), so its gap to FEM is not a discretization error.")


def summary_notes(summary: pd.DataFrame, table: pd.DataFrame | None = None) -> list[str]:
    """Plain-language lines for the Markdown table (plus :func:`mode_lock_note` when ``table`` is given)."""
    notes = []
    for r in summary.itertuples(index=False):
        if math.isnan(r.gap_at_max_n_pct) and math.isnan(r.first_n):
            notes.append(f"{r.quantity}: n/a (the station is at rest in these runs).")
            continue
        tol = f"{r.tol_pct:g} %"
        if math.isnan(r.first_n):
            text = f"{r.quantity}: the change vs N-1 never falls below {tol} up to N = {r.max_n:.0f}"
        else:
            text = (f"{r.quantity}: first below {tol} vs N-1 at N = {r.first_n:.0f} (gap to FEM "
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
