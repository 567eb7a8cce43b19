"""Convergence of the assumed modes in N against the linear finite elements (thesis 4.1: "converges by N = 5").

Sources side by side, m_s = 200 t from rest:

* simulated runs over N: the thesis' sine basis (case ``convergence``, source ``assumed_modes_simulated``)
  and the hierarchical Legendre basis (case ``convergence_legendre``, source ``legendre_simulated``);
* simulated FEM runs over elements (case ``convergence_fem``, ``fem_simulated``);
* linear modes only, which need no time integration: each basis over N (``<basis>_linear_modes``) and the FEM
  over elements (``fem_linear_modes``), coarse meshes beside N and fine meshes as the reference, and the
  Richardson extrapolation of the two finest meshes (``fem_extrapolated``; linear FEM converges as h^2).

Quantities: the first three linear periods (h), the station period (dominant sinusoid of u_1H, h) and the
station amplitude (half peak-to-peak of u_1H, km).
"""
from __future__ import annotations

import math

import numpy as np
import pandas as pd
from omegaconf import DictConfig, OmegaConf

from ..pipeline.api import modes
from ..pipeline.compose import compose
from .tables import at_rest, deviation_pct

QUANTITIES = ("first_mode_period_h", "station_period_h", "station_amplitude_km")  # of the simulated runs
PERIODS = ("first_mode_period_h", "second_mode_period_h", "third_mode_period_h")  # of the linear modes
ALL_QUANTITIES = (*PERIODS, "station_period_h", "station_amplitude_km")
TOL_PCT = 0.1  # "converged": the change from N-1 to N is below 0.1 %
SIMULATED = {"sine": "assumed_modes_simulated", "legendre": "legendre_simulated"}  # basis -> source
LINEAR_BASES = ("sine", "legendre", "legendre_log")
EXTRAPOLATED = "fem_extrapolated"


def linear_source(basis: str) -> str:
    """Source name of a basis' linear-mode series, e.g. ``sine_linear_modes``."""
    return f"{basis}_linear_modes"


def _periods(base: DictConfig, **changes) -> dict:
    """First three linear periods (h) of the config ``base`` with dotted keys changed (``model__n_modes``
    stands for ``model.n_modes``); composed once, changed in a copy (Hydra's compose costs ~0.3 s a call)."""
    cfg = base.copy()
    for key, value in changes.items():
        OmegaConf.update(cfg, key.replace("__", "."), value, merge=False)
    period = modes(cfg)["period"].values
    return {q: float(period[k]) if k < period.size else math.nan for k, q in enumerate(PERIODS)}


def linear_sweep(base_overrides: list[str], n_values, fem_elements, bases=LINEAR_BASES) -> pd.DataFrame:
    """First three linear periods (h) of each basis at N = ``n_values`` and of the FEM on each mesh
    (``fem_elements``, elements per segment), via :func:`sepipe.modes`: columns source, resolution, periods."""
    base = compose(base_overrides)
    rows = [{"source": linear_source(b), "resolution": int(n),
             **_periods(base, model__method="assumed_modes", model__basis=b, model__n_modes=int(n))}
            for b in bases for n in n_values]
    rows += [{"source": "fem_linear_modes", "resolution": int(n),
              **_periods(base, model__method="fem", model__n_elements=int(n))} for n in sorted(fem_elements)]
    return pd.DataFrame(rows)


def richardson(fem_modes: pd.DataFrame) -> dict | None:
    """Periods extrapolated from the two finest FEM meshes, T = T_f + (T_f - T_c) / ((n_f / n_c)^2 - 1)
    (linear elements: error ~ h^2), None with fewer than two meshes."""
    fm = fem_modes.sort_values("resolution")
    if len(fm) < 2:
        return None
    c, f = fm.iloc[-2], fm.iloc[-1]
    r2 = (f["resolution"] / c["resolution"]) ** 2
    return {"source": EXTRAPOLATED, "resolution": int(f["resolution"]),
            **{q: f[q] + (f[q] - c[q]) / (r2 - 1.0) for q in PERIODS if q in fm}}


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


def convergence_table(am_runs: pd.DataFrame, fem_runs: pd.DataFrame, fem_modes: pd.DataFrame | None = None,
                      legendre_runs: pd.DataFrame | None = None, linear: pd.DataFrame | None = None) -> pd.DataFrame:
    """One row per (source, resolution): the quantities, their change vs the previous resolution (%) and the
    gap to the FEM reference (%): simulated quantities against the finest simulated FEM, the linear periods
    against the extrapolated FEM (or the finest FEM linear modes).

    ``am_runs``/``legendre_runs``/``fem_runs`` are metrics tables of the simulated cases; ``fem_modes``
    (columns n_elements and periods) and ``linear`` (:func:`linear_sweep`) are linear-mode series."""
    keep = ["n_modes", "n_elements", *QUANTITIES, "counterweight_amplitude_km"]
    parts = []
    for source, runs, by in ((SIMULATED["sine"], am_runs, "n_modes"), (SIMULATED["legendre"], legendre_runs, "n_modes"),
                             ("fem_simulated", fem_runs, "n_elements")):
        if runs is None or runs.empty:
            continue
        part = _mask_noise(runs[keep].sort_values(by))
        part.insert(0, "source", source)
        part["resolution"] = part[by]
        parts.append(part)
    lin = [] if linear is None or linear.empty else [linear]
    if fem_modes is not None and len(fem_modes):
        fm = fem_modes.rename(columns={"n_elements": "resolution"})
        lin.append(fm[["resolution", *[q for q in PERIODS if q in fm]]].assign(source="fem_linear_modes"))
    if lin:
        lin = pd.concat(lin, ignore_index=True).drop_duplicates(["source", "resolution"], keep="last")
        ext = richardson(lin[lin["source"] == "fem_linear_modes"])
        parts += [g.sort_values("resolution") for _, g in lin.groupby("source", sort=False)]
        if ext is not None:
            parts.append(pd.DataFrame([ext]))
    df = pd.concat(parts, ignore_index=True)
    for q in (*ALL_QUANTITIES, "counterweight_amplitude_km"):
        if q not in df:
            df[q] = np.nan
    by_source = df.groupby("source", sort=False)
    for q in ALL_QUANTITIES:
        df[f"change_{q}_pct"] = by_source[q].transform(lambda x: relative_change_pct(x.to_numpy()))
    df = df[["source", "resolution", *ALL_QUANTITIES, "counterweight_amplitude_km",
             *[f"change_{q}_pct" for q in ALL_QUANTITIES]]]
    ref = reference(df)
    for q in ALL_QUANTITIES:
        df[f"gap_{q}_pct"] = deviation_pct(df[q], ref[q])
    return df


def reference_row(df: pd.DataFrame, q: str) -> pd.Series | None:
    """The row holding the finest FEM value of ``q`` (linear modes for the first period, else simulated FEM;
    the row's ``source`` and ``resolution`` say which), None if there is none."""
    for source in ((EXTRAPOLATED, "fem_linear_modes", "fem_simulated") if q in PERIODS else ("fem_simulated",)):
        sub = df[(df["source"] == source) & df[q].notna()]
        if len(sub):
            return sub.sort_values("resolution").iloc[-1]
    return None


def reference(df: pd.DataFrame) -> dict[str, float]:
    """Finest FEM value of each quantity (:func:`reference_row`), NaN if there is none."""
    rows = {q: reference_row(df, q) for q in ALL_QUANTITIES}
    return {q: math.nan if r is None else float(r[q]) for q, r in rows.items()}


def _sustained(ok: np.ndarray) -> int | None:
    """Index of the first of the trailing run of True in ``ok`` (None if its last entry is False)."""
    if not ok.size or not ok[-1]:
        return None
    k = ok.size - 1
    while k > 0 and ok[k - 1]:
        k -= 1
    return k


def converged_n(df: pd.DataFrame, tol_pct: float = TOL_PCT, source: str = SIMULATED["sine"],
                quantities=None) -> pd.DataFrame:
    """Per quantity of one series ``source`` over N (default: the sine basis' simulated runs, for
    :data:`QUANTITIES`; a linear-mode series gives :data:`PERIODS`), with "change" the relative change of the
    value from N-1 to N (%):

    * ``first_n``: the first N whose change is below ``tol_pct`` (a single small step);
    * ``sustained_n``: the smallest N from which the change stays below ``tol_pct`` for every further N
      (the change from N-1 to N and all later ones; NaN if the last change is not below);
    * ``within_n``: the smallest N from which the gap to the finest FEM (:func:`reference`) stays below
      ``tol_pct`` (NaN if the largest N is not within it);

    and the gap to the finest FEM (%) at ``first_n``, ``sustained_n`` and the largest N (NaN for the station
    period when :func:`mode_lock_note` finds that FEM's fit took the other mode). This is the one
    definition of "converged in N" of the pipeline table and of the reproduction report.
    """
    if quantities is None:
        quantities = QUANTITIES if source in SIMULATED.values() else PERIODS
    am = df[df["source"] == source].sort_values("resolution")
    n = am["resolution"].to_numpy(dtype=float)
    mode_lock = mode_lock_note(df, source) is not None
    rows = []
    for q in quantities:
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


def summary(df: pd.DataFrame, tol_pct: float = TOL_PCT) -> pd.DataFrame:
    """:func:`converged_n` of every series over N in ``df`` (simulated runs of each basis, then each basis'
    linear modes), with a ``source`` column first."""
    sources = [s for s in (*SIMULATED.values(), *map(linear_source, LINEAR_BASES)) if (df["source"] == s).any()]
    parts = [converged_n(df, tol_pct, s).assign(source=s) for s in sources]
    out = pd.concat(parts, ignore_index=True)
    return out[["source", *[c for c in out.columns if c != "source"]]]


def mode_lock_note(df: pd.DataFrame, source: str = SIMULATED["sine"]) -> str | None:
    """A warning when the station period of the finest assumed modes and the finest FEM run are different
    modes (ratio > 1.5): the best-fit sinusoid locks onto whichever of modes 1 and 2 is larger in u_1H."""
    ref = reference(df)
    if "station_period_h" not in df or source not in SIMULATED.values():
        return None
    am = df[(df["source"] == source) & df["station_period_h"].notna()]
    if not len(am) or math.isnan(ref["station_period_h"]):
        return None
    t_am = float(am.sort_values("resolution")["station_period_h"].iloc[-1])
    ratio = max(t_am, ref["station_period_h"]) / min(t_am, ref["station_period_h"])
    if ratio <= 1.5:
        return None
    return (f"station_period_h: the finest assumed modes give {t_am:.3f} h, the finest FEM run "
            f"{ref['station_period_h']:.3f} h: different modes (modes 1 and 2 have similar amplitude in u_1H, "
            "and the best-fit sinusoid takes the larger), so its gap to FEM is not a discretization error.")
