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

from .tables import NOISE_KM

QUANTITIES = ("first_mode_period_h", "station_period_h", "station_amplitude_km")
TOL_PCT = 0.1  # "converged": the change from N-1 to N is below 0.1 %


def fem_linear_modes(base_overrides: list[str], n_elements: list[int]) -> pd.DataFrame:
    """First linear period (h) of the FEM model on each mesh, via :func:`sepipe.modes`.

    Should Newton's equilibrium stall at round-off just above its 1e-13 relative target on a fine mesh (it did
    at 3000 elements, thesis preset, before statics gained its step criterion: |Q| = 2.7e-8 N against a
    target of 1.7e-8 N), it is retried with 1e-12; ``equilibrium_rtol`` records which one was used.
    """
    from . import compose, modes
    from .api import build_model
    from .dataset import modes_dataset
    from .modal import linear_modes
    from .statics import solve_equilibrium

    rows = []
    for n in n_elements:
        cfg = compose([*base_overrides, "model.method=fem", f"model.n_elements={int(n)}"])
        rtol = 1e-13
        try:
            ds = modes(cfg)
        except RuntimeError:  # equilibrium at round-off; see docstring
            rtol = 1e-12
            model = build_model(cfg)
            eq = solve_equilibrium(model, rtol=rtol)
            ds = modes_dataset(model, linear_modes(model, eq.q, cfg.model.n_linear_modes))
        rows.append({"n_elements": int(n), "first_mode_period_h": float(ds["period"].values[0]),
                     "second_mode_period_h": float(ds["period"].values[1]), "equilibrium_rtol": rtol})
    return pd.DataFrame(rows)


def _mask_noise(df: pd.DataFrame) -> pd.DataFrame:
    """Station period and amplitudes of runs at rest (< NOISE_KM, exact equilibrium) are NaN."""
    df = df.copy()
    at_rest = df["station_amplitude_km"] < NOISE_KM
    df.loc[at_rest, ["station_period_h", "station_amplitude_km", "counterweight_amplitude_km"]] = np.nan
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


def reference(df: pd.DataFrame) -> dict[str, float]:
    """Finest FEM value of each quantity: linear modes for the first period, simulated FEM otherwise."""
    out = {}
    for q in QUANTITIES:
        for source in (("fem_linear_modes", "fem_simulated") if q == "first_mode_period_h"
                       else ("fem_simulated",)):
            sub = df[(df["source"] == source) & df[q].notna()]
            if len(sub):
                out[q] = float(sub.sort_values("resolution")[q].iloc[-1])
                break
        else:
            out[q] = math.nan
    return out


def converged_n(df: pd.DataFrame, tol_pct: float = TOL_PCT) -> pd.DataFrame:
    """Per quantity: the smallest N whose change vs N-1 is below ``tol_pct`` (``first_n``), the smallest N
    from which every later change stays below it (``sustained_n``; NaN if the last change is not), and the
    gap to the finest FEM at both N and at the largest N."""
    am = df[df["source"] == "assumed_modes_simulated"].sort_values("resolution")
    n = am["resolution"].to_numpy(dtype=float)
    rows = []
    for q in QUANTITIES:
        ch = am[f"change_{q}_pct"].to_numpy(dtype=float)
        ok = ch < tol_pct  # NaN compares False
        first = n[np.argmax(ok)] if ok.any() else math.nan
        sustained = math.nan
        if ok.size and ok[-1]:
            k = ok.size - 1
            while k > 0 and ok[k - 1]:
                k -= 1
            sustained = n[k]
        gap = am[f"gap_{q}_pct"].to_numpy(dtype=float)

        def gap_at(m):
            return float(gap[n == m][0]) if not math.isnan(m) else math.nan

        rows.append({"quantity": q, "tol_pct": tol_pct, "first_n": first, "sustained_n": sustained,
                     "gap_at_first_n_pct": gap_at(first), "gap_at_sustained_n_pct": gap_at(sustained),
                     "max_n": n[-1] if n.size else math.nan,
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
        notes.append(text + f"; gap to FEM at N = {r.max_n:.0f}: {r.gap_at_max_n_pct:+.3f} %.")
    lock = mode_lock_note(table) if table is not None else None
    if lock:
        notes.append(lock)
    notes.append(f"Runs at rest (station amplitude < {NOISE_KM:g} km, exact equilibrium) have no period or "
                 "amplitude: n/a.")
    return notes
