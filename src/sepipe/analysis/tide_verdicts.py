"""The tides study's decisions (issue 22): frames of :mod:`sepipe.analysis.tide_study` and the month run's
metrics in, frozen records out; rendering/report/tides.py only words them.

* :func:`convergence`: the largest relative change of a period and of a line amplitude between the two
  resolutions of the taper table;
* :func:`crossings`: the taper ratios at which a mode's period crosses a tidal line's (linear in log taper);
* :func:`pearson`: the verdict on "not lower than three": the crossings below and above 3, and the largest
  response (which line, direction, point) at the lowest, at 3 and at the preset's taper;
* :func:`detuning`: per key, its range's response and the value that halves the out-of-plane pendulum's K1
  response, with the pendulum's period there;
* :func:`month`: the month run's excursions and K1 amplitude per series, at its two resolutions.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

MODES = {"longitudinal_h": "first longitudinal", "pendulum_h": "in-plane pendulum", "lateral_h": "first lateral",
         "out_of_plane_h": "out-of-plane pendulum", "out_of_plane_2_h": "second out-of-plane"}
PEARSON_TAPER = 3.0
AMPLITUDE_FLOOR_KM = 1e-6  # amplitudes below this (a millimetre) are not compared between resolutions


@dataclass(frozen=True)
class Convergence:
    n_coarse: int
    n_fine: int
    period_change: float  # largest relative change of a period
    amplitude_change: float  # largest relative change of an amplitude above the floor


@dataclass(frozen=True)
class Crossing:
    mode: str
    line: str
    line_period_h: float
    taper: float


@dataclass(frozen=True)
class Largest:
    taper: float
    point: str
    direction: str
    line: str
    amplitude_km: float
    out_of_plane_h: float
    k1_detuning_pct: float  # (K1 period - out-of-plane pendulum period) / K1 period


@dataclass(frozen=True)
class Pearson:
    below: tuple  # Crossing records below the taper ratio 3
    above: tuple
    largest: tuple  # Largest at the lowest taper, at 3 (or the nearest), at the preset's, at the highest
    k1_growth: float  # K1 out-of-plane response at the station, highest taper over lowest
    preset_detuning_pct: float  # the preset's out-of-plane pendulum short of K1 (%)
    preset_beat_days: float  # 1 / |1/T_pendulum - 1/T_K1|: the run length that separates the two (days)
    k1_dominates: bool  # the largest response is the out-of-plane one at K1 at every taper picked
    below_k1: bool  # the out-of-plane pendulum is shorter than K1 at every taper studied


@dataclass(frozen=True)
class Detuning:
    """One key of the detuning table: its range and the response at its ends, and the value that halves the
    case's response (None if none in the range) with the out-of-plane pendulum's period there."""

    key: str
    baseline: float
    lo: float
    hi: float
    amplitude_lo_km: float
    amplitude_hi_km: float
    amplitude_km: float  # the case's
    value: float | None
    out_of_plane_h: float | None


def _fine(table: pd.DataFrame) -> pd.DataFrame:
    return table[table["n_modes"] == table["n_modes"].max()]


def convergence(table: pd.DataFrame) -> Convergence:
    ns = sorted(table["n_modes"].unique())
    a, b = (table[table["n_modes"] == n].set_index(["taper_ratio", "point", "direction", "line"]) for n in ns[-2:])
    per = [c for c in MODES if c in table]
    pa, pb = a.groupby(level=0)[per].first(), b.groupby(level=0)[per].first()
    dp = float(np.nanmax(np.abs(pb.values - pa.values) / np.abs(pb.values)))
    big = b["amplitude_km"] > AMPLITUDE_FLOOR_KM
    da = float(np.max(np.abs(b["amplitude_km"][big] - a["amplitude_km"][big]) / b["amplitude_km"][big]))
    return Convergence(int(ns[-2]), int(ns[-1]), dp, da)


def crossings(table: pd.DataFrame) -> list[Crossing]:
    fine = _fine(table)
    modes = fine.groupby("taper_ratio")[[c for c in MODES if c in fine]].first().sort_index()
    lines = fine.groupby("line")["line_period_h"].first()
    x = np.log(modes.index.to_numpy(dtype=float))
    out = []
    for col, name in MODES.items():
        if col not in modes:
            continue
        y = modes[col].to_numpy()
        for line, lp in lines.items():
            d = y - lp
            for i in np.flatnonzero(d[:-1] * d[1:] < 0):
                xc = x[i] - d[i] * (x[i + 1] - x[i]) / (d[i + 1] - d[i])
                out.append(Crossing(name, str(line), float(lp), float(np.exp(xc))))
    return sorted(out, key=lambda c: c.taper)


def _largest(fine: pd.DataFrame, taper: float, k1_h: float) -> Largest:
    row = fine[fine["taper_ratio"] == taper].sort_values("amplitude_km").iloc[-1]
    oop = float(row["out_of_plane_h"])
    return Largest(float(taper), str(row["point"]), str(row["direction"]), str(row["line"]),
                   float(row["amplitude_km"]), oop, 100.0 * (k1_h - oop) / k1_h)


def pearson(table: pd.DataFrame, preset_taper: float) -> Pearson:
    fine = _fine(table)
    tapers = np.sort(fine["taper_ratio"].unique())
    k1_h = float(fine.loc[fine["line"] == "K1", "line_period_h"].iloc[0])
    at3 = tapers[np.argmin(np.abs(tapers - PEARSON_TAPER))]
    preset = tapers[np.argmin(np.abs(tapers - preset_taper))]
    picks = dict.fromkeys([tapers[0], at3, preset, tapers[-1]])
    cr = crossings(table)
    k1 = fine[(fine["line"] == "K1") & (fine["point"] == "station") & (fine["direction"] == "out_of_plane")]
    k1 = k1.set_index("taper_ratio")["amplitude_km"].sort_index()
    at_preset = _largest(fine, preset, k1_h)
    beat = 1.0 / abs(1.0 / at_preset.out_of_plane_h - 1.0 / k1_h) / 24.0
    largest = tuple(_largest(fine, t, k1_h) for t in picks)
    return Pearson(tuple(c for c in cr if c.taper < PEARSON_TAPER), tuple(c for c in cr if c.taper >= PEARSON_TAPER),
                   largest, float(k1.iloc[-1] / k1.iloc[0]), at_preset.k1_detuning_pct, float(beat),
                   all(r.line == "K1" and r.direction == "out_of_plane" for r in largest),
                   bool((fine["out_of_plane_h"] < k1_h).all()))


def detuning(table: pd.DataFrame) -> list[Detuning]:
    """Per key of the detuning table (in its order): :class:`Detuning`."""
    out = []
    for key, grp in table.groupby("key", sort=False):
        grid = grp[grp["halving"] == 0].sort_values("value")
        half = grp[grp["halving"] == 1]
        base = float(grp["baseline"].iloc[0])
        at_base = grid.iloc[int(np.argmin(np.abs(grid["value"].to_numpy() - base)))]
        h = half.iloc[0] if len(half) else None
        out.append(Detuning(str(key), base, float(grid["value"].iloc[0]), float(grid["value"].iloc[-1]),
                            float(grid["amplitude_km"].iloc[0]), float(grid["amplitude_km"].iloc[-1]),
                            float(at_base["amplitude_km"]), None if h is None else float(h["value"]),
                            None if h is None else float(h["out_of_plane_h"])))
    return out


def month(metrics: pd.DataFrame) -> pd.DataFrame:
    """Per resolution (``n_modes``) of the month run: the largest excursion and the K1 amplitude (km) of each
    displacement series, and the relative change between the two resolutions (row ``change``)."""
    series = [c[len("excursion_"):-3] for c in metrics.columns if c.startswith("excursion_")]
    if not series:  # runs too short to separate a line carry no tide metrics
        return pd.DataFrame()
    rows = []
    for _, r in metrics.sort_values("n_modes").iterrows():
        rows.append({"n_modes": int(r["n_modes"]), **{f"{s}": float(r[f"excursion_{s}_km"]) for s in series},
                     **{f"{s}_K1": float(r.get(f"tide_{s}_K1_km", np.nan)) for s in series}})
    out = pd.DataFrame(rows).set_index("n_modes")
    if len(out) >= 2:
        out.loc["change"] = (out.iloc[-1] - out.iloc[-2]).abs() / out.iloc[-1].abs()
    return out
