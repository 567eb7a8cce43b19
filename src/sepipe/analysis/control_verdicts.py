"""The verdict of the control study (Edwards' claim) as plain records, for the section "Oscillation control at the
anchor and the counterweight" of ``report/STUDIES.md`` (:mod:`sepipe.rendering.report.control` words them).

Inputs: the run records of :func:`sepipe.analysis.control_runs.run_records` (thesis units: km, h, m/s, kW, GJ),
the per-actuator optimal gains (:func:`sepipe.analysis.control_runs.best_rows`), the closed-loop locus and the
sensor-delay table of rule compute_control_locus. Per actuator, each of its runs at the optimal gain with an
ideal sensor and the assumed limits (the "nominal" runs) is compared with the free run of the same case and
counterweight: it "eliminates" the oscillation when every such run leaves at most :data:`ELIMINATED` of the free
amplitude at 72 h and settles within the run, "reduces" it at most :data:`DAMPED`, else it "fails". The keys
and labels of the records name the template blocks that word them.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from .control_runs import ACTUATORS, close, order
from .locus_verdicts import DELAY, slowest_mode, tau

__all__ = ["DAMPED", "ELIMINATED", "ActuatorVerdict", "Comparison", "DelayCaveat", "Verdict", "actuator_verdict",
           "comparison", "delay_caveat", "verdict"]

ELIMINATED = 0.01  # "eliminated": 72 h amplitude at most this fraction of the free run's, and settled
DAMPED = 0.5  # "damped": 72 h amplitude at most this fraction of the free run's


@dataclass(frozen=True)
class ActuatorVerdict:
    """The verdict on one actuator. ``key``: "eliminates", "reduces" or "fails" (None: no nominal run, and every
    other field empty). Over its ``n`` nominal runs (``runs``: names): the amplitude left at 24 h and 72 h in %
    of the free run's (``r24_*``, ``r72_*``), the free and its own 72 h amplitudes (km); ``tau``: its first
    mode's e-folding time at the optimal gain (h, NaN without it); ``n_never``: runs that never settle, the others'
    settling times (``t_*``, h) and in first-mode periods (``p_*``; all None if none settles); the largest stroke,
    rate, power and their runs; the actuator's work span (GJ; ``work_out``: negative in every run); ``clipped``:
    (run, % of the time the command is clipped) of the runs where it is; ``others``: (run, gain, 72 h ratio,
    settling time h, duration h) of its runs at other gains (ideal sensor, assumed limits), ``others_slower``:
    each settles later than the nominal run of its case (else the fastest)."""
    name: str
    key: str | None
    n: int = 0
    runs: tuple = ()
    r24_lo: float = math.nan
    r24_hi: float = math.nan
    r72_lo: float = math.nan
    r72_hi: float = math.nan
    free72_lo: float = math.nan
    free72_hi: float = math.nan
    a72_lo: float = math.nan
    a72_hi: float = math.nan
    tau: float = math.nan
    n_never: int = 0
    t_lo: float | None = None
    t_hi: float | None = None
    p_lo: float | None = None
    p_hi: float | None = None
    stroke: float = math.nan
    stroke_run: str = ""
    rate: float = math.nan
    rate_run: str = ""
    power: float = math.nan
    power_run: str = ""
    work_lo: float = math.nan
    work_hi: float = math.nan
    work_out: bool = False
    clipped: tuple = ()
    others: tuple = ()
    others_slower: bool = False


def actuator_verdict(recs: pd.DataFrame, name: str, best: dict | None) -> ActuatorVerdict:
    """The verdict on ``name`` from the run records; ``best``: its optimal-gain row (:func:`best_rows`) or None."""
    mine = recs[recs["actuator"] == name].dropna(subset=["ratio_72"]) if len(recs) else recs
    opt = mine[mine["nominal"]] if len(mine) else mine
    if opt.empty:
        return ActuatorVerdict(name=name, key=None)
    rest = mine[~mine["optimal"] & (mine["delay"] == 0) & mine["default_limits"]]
    settled = np.isfinite(opt["time_below_1km_h"])
    key = ("eliminates" if (opt["ratio_72"] <= ELIMINATED).all() and settled.all()
           else "reduces" if (opt["ratio_72"] <= DAMPED).all() else "fails")
    t = opt["time_below_1km_h"][settled]
    periods = t / opt["first_mode_period_h"][settled]
    big = {k: opt.loc[opt[k].idxmax()] for k in ("peak_stroke_km", "peak_rate_m_s", "peak_power_kW")}
    clip = opt["rate_limited_fraction"].fillna(0) + opt["stroke_limited_fraction"].fillna(0)

    def reference(case):  # the optimal run's settling time in the same case, else the fastest
        same = opt.loc[settled & (opt["case"] == case), "time_below_1km_h"]
        return same.min() if len(same) else t.min()

    slower = bool(len(rest)) and len(t) > 0 and all(
        not math.isfinite(r.time_below_1km_h) or r.time_below_1km_h > reference(r.case) for r in rest.itertuples())
    return ActuatorVerdict(
        name=name, key=key, n=len(opt), runs=tuple(opt["name"]), r24_lo=100 * opt["ratio_24"].min(),
        r24_hi=100 * opt["ratio_24"].max(), r72_lo=100 * opt["ratio_72"].min(), r72_hi=100 * opt["ratio_72"].max(),
        free72_lo=opt["free_72"].min(), free72_hi=opt["free_72"].max(), a72_lo=opt["amplitude_72h_km"].min(),
        a72_hi=opt["amplitude_72h_km"].max(), tau=tau(best["decay_rate_per_h"]) if best is not None else math.nan,
        n_never=int((~settled).sum()), t_lo=t.min() if len(t) else None, t_hi=t.max() if len(t) else None,
        p_lo=periods.min() if len(t) else None, p_hi=periods.max() if len(t) else None,
        stroke=big["peak_stroke_km"]["peak_stroke_km"], stroke_run=big["peak_stroke_km"]["name"],
        rate=big["peak_rate_m_s"]["peak_rate_m_s"], rate_run=big["peak_rate_m_s"]["name"],
        power=big["peak_power_kW"]["peak_power_kW"], power_run=big["peak_power_kW"]["name"],
        work_lo=opt["work"].min(), work_hi=opt["work"].max(), work_out=bool((opt["work"] < 0).all()),
        clipped=tuple((r["name"], 100 * c) for (_, r), c in zip(opt.iterrows(), clip) if c > 0),
        others=tuple((r["name"], r["control_gain"], r["ratio_72"], r["time_below_1km_h"], r["duration_h"])
                     for _, r in rest.iterrows()),
        others_slower=slower)


def _cmp(a: float, b: float, smaller: str, larger: str) -> str:
    return "equal" if close(a, b) else smaller if a < b else larger


@dataclass(frozen=True)
class Comparison:
    """The two actuators' first nominal runs after the same start (case control_offset). ``same``: their settling
    times agree within :data:`sepipe.analysis.control_runs.SAME` (then only ``offset_km`` and ``t_fast`` count).
    Else ``fast`` settles ``factor`` times faster than ``slow``; the first modes' e-folding times (h) and their
    ratio; ``slowest``: the fast one's slowest closed-loop mode if not its first (``name``, ``mode``, ``rate``,
    ``first``; None); ``residual_less``: the actuator that leaves less at 72 h, ``residual_ratio`` its factor;
    the peak stroke, rate and power of both, with ``*_cmp`` the fast one's against the slow one's: "equal" (within
    SAME), "less"/"more" (stroke, power) or "lower"/"higher" (rate)."""
    offset_km: float
    same: bool
    t_fast: float
    fast: str = ""
    slow: str = ""
    factor: float = math.nan
    t_slow: float = math.nan
    tau_fast: float = math.nan
    tau_slow: float = math.nan
    efold_ratio: float = math.nan
    slowest: dict | None = None
    residual_less: str = ""
    residual_ratio: float = math.nan
    residual_lo: float = math.nan
    residual_hi: float = math.nan
    stroke_cmp: str = "equal"
    stroke_fast: float = math.nan
    stroke_slow: float = math.nan
    rate_cmp: str = "equal"
    rate_fast: float = math.nan
    rate_slow: float = math.nan
    power_cmp: str = "equal"
    power_fast: float = math.nan
    power_slow: float = math.nan


def comparison(recs: pd.DataFrame, bests: dict, locus=None) -> Comparison | None:
    """None without nominal runs of two actuators that settle in case control_offset."""
    if recs.empty:
        return None
    opt = recs[recs["nominal"] & (recs["case"] == "control_offset") & np.isfinite(recs["time_below_1km_h"])]
    first = {a: g.iloc[0] for a, g in opt.groupby("actuator", sort=False)}
    if len(first) < 2:
        return None
    fast, slow = sorted(first, key=lambda a: first[a]["time_below_1km_h"])[:2]
    f, w = first[fast], first[slow]
    if close(f["time_below_1km_h"], w["time_below_1km_h"]):
        return Comparison(offset_km=f["initial_station_offset_km"], same=True, t_fast=f["time_below_1km_h"])
    taus = {a: tau(bests[a]["decay_rate_per_h"]) if a in bests else math.nan for a in (fast, slow)}
    a72 = {a: first[a]["amplitude_72h_km"] for a in (fast, slow)}
    return Comparison(
        offset_km=f["initial_station_offset_km"], same=False, t_fast=f["time_below_1km_h"], fast=fast, slow=slow,
        factor=w["time_below_1km_h"] / f["time_below_1km_h"], t_slow=w["time_below_1km_h"], tau_fast=taus[fast],
        tau_slow=taus[slow], efold_ratio=taus[slow] / taus[fast], slowest=slowest_mode(locus, fast, bests.get(fast)),
        residual_less=min(a72, key=a72.get), residual_ratio=max(a72.values()) / min(a72.values()),
        residual_lo=min(a72.values()), residual_hi=max(a72.values()),
        stroke_cmp=_cmp(f["peak_stroke_km"], w["peak_stroke_km"], "less", "more"), stroke_fast=f["peak_stroke_km"],
        stroke_slow=w["peak_stroke_km"], rate_cmp=_cmp(f["peak_rate_m_s"], w["peak_rate_m_s"], "lower", "higher"),
        rate_fast=f["peak_rate_m_s"], rate_slow=w["peak_rate_m_s"],
        power_cmp=_cmp(f["peak_power_kW"], w["peak_power_kW"], "less", "more"), power_fast=f["peak_power_kW"],
        power_slow=w["peak_power_kW"])


@dataclass(frozen=True)
class DelayCaveat:
    """What the sensor-delay table (at its finest N, ``n``) says about a real sensor: ``grows``: some mode grows
    from the delay ``delay`` (s) on, ``fast_delay``: the delay from which one e-folds within the runs'
    ``duration_h`` (None if that is the same delay, or never); without growth ``delay`` is the longest delay
    computed."""
    grows: bool
    delay: float
    n: int
    fast_delay: float | None
    duration_h: float


def delay_caveat(delay, duration_h: float) -> DelayCaveat | None:
    """None without a usable delay table or without a delay > 0."""
    if delay is None or delay.empty or not DELAY <= set(delay.columns):
        return None
    n = int(delay["n_modes"].max())
    d = delay[(delay["n_modes"] == n) & (delay["delay_s"] > 0)]
    grows = d[d["max_growth_per_h"] > 0]
    if len(grows):
        fast = grows[grows["max_growth_per_h"] > 1.0 / duration_h] if math.isfinite(duration_h) else grows.iloc[:0]
        faster = len(fast) and fast["delay_s"].min() > grows["delay_s"].min()
        return DelayCaveat(grows=True, delay=grows["delay_s"].min(), n=n,
                           fast_delay=fast["delay_s"].min() if faster else None, duration_h=duration_h)
    return DelayCaveat(grows=False, delay=d["delay_s"].max(), n=n, fast_delay=None, duration_h=duration_h) \
        if len(d) else None


@dataclass(frozen=True)
class Verdict:
    """The verdict on every actuator (:data:`ACTUATORS` first, then any other in the runs), the comparison of two
    (None), and ``common``: the key all actuators share when there are at least two and they agree (else None)."""
    actuators: tuple
    comparison: Comparison | None
    common: str | None


def verdict(recs: pd.DataFrame, bests: dict, locus=None) -> Verdict:
    names = sorted(set(ACTUATORS) | set(recs["actuator"]), key=lambda a: (order(a), a))
    each = tuple(actuator_verdict(recs, name, bests.get(name)) for name in names)
    keys = {v.key for v in each}
    return Verdict(actuators=each, comparison=comparison(recs, bests, locus),
                   common=next(iter(keys)) if len(keys) == 1 and len(each) >= 2 else None)
