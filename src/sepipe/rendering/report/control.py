"""Report section "Oscillation control at the anchor and the counterweight (Edwards' claim)" of
``report/STUDIES.md``: the entry point :func:`control_markdown`, which assembles the section, and the text on
the limits and the verdict.

The section formats the run catalog of the cases control_offset and control_counterweight (and control_transit,
:mod:`.control_transit`; thesis units, the
columns of :mod:`sepipe.analysis.control_metrics`, plus the runs' own settings :data:`RUN_SETTINGS` where the
caller read them from the files, :func:`sepipe.rendering.control_figures.with_run_settings`), the closed-loop
locus of each actuator against its gain, the per-actuator optimal gains and the sensor-delay table of
:mod:`sepipe.analysis.control_locus`; its wording is ``templates/control.md``. Every number in the text comes
from these inputs, from the runs' control settings (``settings``; default: the most common value among the
runs, else the schema's defaults) or from the model's constants (:mod:`sepipe.physics.control.actuator`). The verdict
is decided here from the numbers, per actuator: each of its runs at the optimal gain, with an ideal sensor and
the assumed limits, is compared with the free run of the same case and counterweight. A missing case, locus,
gain table, delay table or free run gives a "not computed" line.

The run records, their classification (optimal gain, assumed limits, free twin) and the per-case run tables
are in :mod:`.control_runs`, the gain locus and the sensor-delay table in :mod:`.control_locus`; the public
names of both are importable from here too.
"""
from __future__ import annotations

import math
from numbers import Real

import numpy as np
import pandas as pd

from ...analysis.control_metrics import SETTLED_KM
from ...physics.control.actuator import SENSOR_STAGES, STROKE_ZONE
from ..markdown import fmt
from .control_locus import (BARELY, CRITICAL, DELAY, LOCUS, MOVED, RESOLUTION,  # noqa: F401
                            _delay, _duration, _locus, _tau)
from .control_runs import (ACTUATORS, CASES, GAIN_TOLERANCE, HEAD, METRICS, RECORD, RUN_SETTINGS,  # noqa: F401
                           SAME, SETTINGS, T, TWIN_KEYS, _close, _counterweight, _energy, _exceeded, _num, _offset,
                           _order, _records, _rows, _settled, best_rows, default_settings, nominal,
                           reference_settings)
from .control_delay import converged_caveat, delay_markdown, slowest_mode
from .control_transit import transit_section
from .prose import fill, join

__all__ = ["ACTUATORS", "CASES", "RUN_SETTINGS", "best_rows", "control_markdown", "default_settings", "nominal",
           "reference_settings"]

ELIMINATED = 0.01  # "eliminated": 72 h amplitude at most this fraction of the free run's, and settled
DAMPED = 0.5  # "damped": 72 h amplitude at most this fraction of the free run's


# --- the limits --------------------------------------------------------------------------------------------
def _limits_section(recs: pd.DataFrame) -> str:
    if recs.empty:
        return fill(T, "limits.not_computed")
    variants = []
    for _, r in recs[recs["optimal"] & (recs["delay"] == 0) & ~recs["default_limits"]].iterrows():
        ref = recs[recs["nominal"] & (recs["actuator"] == r["actuator"]) & (recs["case"] == r["case"])]
        if ref.empty:
            continue
        ref = ref.iloc[0]
        stroke_changed = not np.isclose(r["stroke_limit"], ref["stroke_limit"])
        rate_changed = not np.isclose(r["rate_limit"], ref["rate_limit"])
        what = fill(T, "limits.both" if stroke_changed and rate_changed else
                    "limits.stroke" if stroke_changed else "limits.rate",
                    stroke=r["stroke_limit"], rate=r["rate_limit"])
        t, t0 = r["time_below_1km_h"], ref["time_below_1km_h"]
        if not math.isfinite(t):
            verdict = fill(T, "limits.never", name=r["actuator"])
        elif not math.isfinite(t0) or t < t0 * (1 - SAME):
            verdict = fill(T, "limits.faster", name=r["actuator"], factor=t0 / t if math.isfinite(t0) else math.nan)
        elif t > t0 * (1 + SAME):
            verdict = fill(T, "limits.slower", name=r["actuator"], factor=t / t0)
        else:
            verdict = fill(T, "limits.same", name=r["actuator"])
        variants.append({"verdict": verdict, "what": what, "run": r["name"], "ref": ref["name"],
                         "ref_limits": (f"{fmt(ref['stroke_limit'], '{:g}')} km and "
                                        f"{fmt(ref['rate_limit'], '{:g}')} m/s"),
                         "settled_km": SETTLED_KM, "t": _settled(t, r["duration_h"]),
                         "t0": _settled(t0, ref["duration_h"]), "a24": r["amplitude_24h_km"],
                         "a24_0": ref["amplitude_24h_km"], "a72": r["amplitude_72h_km"],
                         "a72_0": ref["amplitude_72h_km"], "stroke": r["peak_stroke_km"],
                         "stroke_0": ref["peak_stroke_km"], "rate": r["peak_rate_m_s"], "rate_0": ref["peak_rate_m_s"],
                         "power": r["peak_power_kW"], "power_0": ref["peak_power_kW"],
                         "rate_pct": 100 * r["rate_limited_fraction"],
                         "stroke_pct": 100 * r["stroke_limited_fraction"]})
    variant_text = " ".join(fill(T, "limits.variant", **v) for v in variants) or fill(T, "limits.no_variants")
    clip = recs["rate_limited_fraction"].fillna(0) + recs["stroke_limited_fraction"].fillna(0)
    hit = recs[clip > 0]
    if len(hit):
        worst = recs.loc[clip.idxmax()]
        nom = recs[recs["nominal"]]
        nom_hit = nom[clip[nom.index] > 0]
        at_limits = (fill(T, "limits.clipped.at_limits", n_nominal=len(nom_hit), n_all=len(nom),
                          runs=", ".join(nom_hit["name"]), pct=100 * clip[nom_hit.index].max()) if len(nom_hit) else "")
        clipped = fill(T, "limits.clipped", n_hit=len(hit), n=len(recs), worst=worst["name"],
                       worst_pct=100 * worst["rate_limited_fraction"],
                       worst_stroke_pct=100 * worst["stroke_limited_fraction"], at_limits=at_limits)
    else:
        clipped = fill(T, "limits.clipped.none", n=len(recs))
    over = recs[(recs["stroke_exceeded"] > 0) | (recs["rate_exceeded"] > 0)]
    beyond = (fill(T, "limits.beyond.some", runs=join(T, "limits.beyond.run",
                                                      [{"name": r["name"], "what": _exceeded(r)}
                                                       for _, r in over.iterrows()]))
              if len(over) else fill(T, "limits.beyond.none"))
    return fill(T, "limits.text", variants=variant_text, clipped=clipped, beyond=beyond)


# --- the verdict -------------------------------------------------------------------------------------------
def _verdict_actuator(recs: pd.DataFrame, name: str, best: dict | None):
    """(key or None, paragraph) of the verdict on ``name``: key "eliminates", "reduces" or "fails"."""
    mine = recs[recs["actuator"] == name].dropna(subset=["ratio_72"]) if len(recs) else recs
    opt = mine[mine["nominal"]] if len(mine) else mine
    if opt.empty:
        return None, fill(T, "verdict.not_computed", name=name)
    rest = mine[~mine["optimal"] & (mine["delay"] == 0) & mine["default_limits"]]
    settled = np.isfinite(opt["time_below_1km_h"])
    key = ("eliminates" if (opt["ratio_72"] <= ELIMINATED).all() and settled.all()
           else "reduces" if (opt["ratio_72"] <= DAMPED).all() else "fails")
    t = opt["time_below_1km_h"][settled]
    periods = t / opt["first_mode_period_h"][settled]
    tau = _tau(best["decay_rate_per_h"]) if best is not None else math.nan
    never = fill(T, "verdict.never", k=int((~settled).sum())) if (~settled).any() else ""
    speed = (fill(T, "verdict.settle" if math.isfinite(tau) else "verdict.settle.no_tau", tau=tau, t_lo=t.min(),
                  t_hi=t.max(), p_lo=periods.min(), p_hi=periods.max(), settled_km=SETTLED_KM, never=never)
             if len(t) else fill(T, "verdict.never_all", settled_km=SETTLED_KM))
    big = {k: opt.loc[opt[k].idxmax()] for k in ("peak_stroke_km", "peak_rate_m_s", "peak_power_kW")}
    work = opt["work"]
    cost = fill(T, "verdict.cost", stroke=big["peak_stroke_km"]["peak_stroke_km"],
                stroke_run=big["peak_stroke_km"]["name"], rate=big["peak_rate_m_s"]["peak_rate_m_s"],
                rate_run=big["peak_rate_m_s"]["name"], power=big["peak_power_kW"]["peak_power_kW"],
                power_run=big["peak_power_kW"]["name"],
                work=fill(T, "verdict.work.out" if (work < 0).all() else "verdict.work", name=name,
                          work_lo=work.min(), work_hi=work.max()))
    clip = opt["rate_limited_fraction"].fillna(0) + opt["stroke_limited_fraction"].fillna(0)
    clipped = (fill(T, "verdict.clipped", runs=join(T, "verdict.clipped.run",
                                                    [{"name": r["name"], "pct": 100 * c}
                                                     for (_, r), c in zip(opt.iterrows(), clip) if c > 0], sep=", "))
               if (clip > 0).any() else fill(T, "verdict.clipped.none"))
    others = ""
    if len(rest):
        def reference(case):  # the optimal run's settling time in the same case, else the fastest
            same = opt.loc[settled & (opt["case"] == case), "time_below_1km_h"]
            return same.min() if len(same) else t.min()

        slower = len(t) > 0 and all(not math.isfinite(r.time_below_1km_h) or r.time_below_1km_h > reference(r.case)
                                    for r in rest.itertuples())
        records = [{"name": r["name"], "gain": r["control_gain"], "ratio": r["ratio_72"],
                    "t": _settled(r["time_below_1km_h"], r["duration_h"])} for _, r in rest.iterrows()]
        others = fill(T, "verdict.others.slower" if slower else "verdict.others",
                      runs=join(T, "verdict.other", records))
    runs = fill(T, "verdict.runs", n=len(opt), runs=", ".join(opt["name"]),
                r24_lo=100 * opt["ratio_24"].min(), r24_hi=100 * opt["ratio_24"].max(),
                r72_lo=100 * opt["ratio_72"].min(), r72_hi=100 * opt["ratio_72"].max(),
                free72_lo=opt["free_72"].min(), free72_hi=opt["free_72"].max(),
                a72_lo=opt["amplitude_72h_km"].min(), a72_hi=opt["amplitude_72h_km"].max())
    return key, fill(T, f"verdict.{key}", name=name, runs=runs, eliminated_pct=100 * ELIMINATED,
                     damped_pct=100 * DAMPED, settled_km=SETTLED_KM, speed=speed, cost=cost, clipped=clipped,
                     others=others)


def _word(a: float, b: float, smaller: str, larger: str) -> str:
    return fill(T, "equal") if _close(a, b) else fill(T, smaller if a < b else larger)


def _compare(recs: pd.DataFrame, bests: dict, locus=None) -> tuple[str, dict]:
    """The two actuators' optimal runs after the same start (control_offset): the paragraph, and ``fast``,
    ``slow``, ``factor`` (of the settling times) if one settles faster."""
    if recs.empty:
        return "", {}
    opt = recs[recs["nominal"] & (recs["case"] == "control_offset") & np.isfinite(recs["time_below_1km_h"])]
    first = {a: g.iloc[0] for a, g in opt.groupby("actuator", sort=False)}
    if len(first) < 2:
        return "", {}
    fast, slow = sorted(first, key=lambda a: first[a]["time_below_1km_h"])[:2]
    f, w = first[fast], first[slow]
    offset_km = f["initial_station_offset_km"]
    if _close(f["time_below_1km_h"], w["time_below_1km_h"]):
        return fill(T, "verdict.compare.same", offset_km=offset_km, t=f["time_below_1km_h"]), {}
    tau = {a: _tau(bests[a]["decay_rate_per_h"]) if a in bests else math.nan for a in (fast, slow)}
    factor = w["time_below_1km_h"] / f["time_below_1km_h"]
    slowest = slowest_mode(locus, fast, bests.get(fast))
    a72 = {a: first[a]["amplitude_72h_km"] for a in (fast, slow)}
    less = min(a72, key=a72.get)
    return fill(T, "verdict.compare", offset_km=offset_km, fast=fast, slow=slow,
                factor=factor, t_fast=f["time_below_1km_h"],
                t_slow=w["time_below_1km_h"], tau_fast=tau[fast], tau_slow=tau[slow],
                efold_ratio=tau[slow] / tau[fast],
                slowest=fill(T, "verdict.compare.slowest", **slowest) if slowest else "",
                residual_less=less, residual_ratio=max(a72.values()) / min(a72.values()),
                residual_lo=min(a72.values()), residual_hi=max(a72.values()),
                stroke_cmp=_word(f["peak_stroke_km"], w["peak_stroke_km"], "less", "more"),
                stroke_fast=f["peak_stroke_km"], stroke_slow=w["peak_stroke_km"],
                rate_cmp=_word(f["peak_rate_m_s"], w["peak_rate_m_s"], "lower", "higher"),
                rate_fast=f["peak_rate_m_s"], rate_slow=w["peak_rate_m_s"],
                power_cmp=_word(f["peak_power_kW"], w["peak_power_kW"], "less", "more"),
                power_fast=f["peak_power_kW"], power_slow=w["peak_power_kW"]), {"fast": fast, "slow": slow,
                                                                                 "factor": factor}


def _delay_caveat(delay, duration_h: float) -> str:
    if delay is None or delay.empty or not DELAY <= set(delay.columns):
        return ""
    n = int(delay["n_modes"].max())
    d = delay[(delay["n_modes"] == n) & (delay["delay_s"] > 0)]
    grows = d[d["max_growth_per_h"] > 0]
    if len(grows):
        fast = grows[grows["max_growth_per_h"] > 1.0 / duration_h] if math.isfinite(duration_h) else grows.iloc[:0]
        fast_text = (fill(T, "verdict.delay.fast", delay=fast["delay_s"].min(), duration_h=duration_h)
                     if len(fast) and fast["delay_s"].min() > grows["delay_s"].min() else "")
        return fill(T, "verdict.delay", delay=grows["delay_s"].min(), n=n, fast=fast_text)
    return fill(T, "verdict.delay.none", delay=d["delay_s"].max()) if len(d) else ""


def _verdict(recs: pd.DataFrame, bests: dict, delay, locus=None, converged: dict | None = None) -> list[str]:
    names = sorted(set(ACTUATORS) | set(recs["actuator"]), key=lambda a: (_order(a), a))
    keys, parts = {}, []
    for name in names:
        keys[name], text = _verdict_actuator(recs, name, bests.get(name))
        parts.append(text)
    compare, fastest = _compare(recs, bests, locus)
    if compare:
        parts.append(compare)
    caveat = converged_caveat(converged) or _delay_caveat(delay, _duration(recs))
    key = next(iter(set(keys.values()))) if len(set(keys.values())) == 1 else None
    if key is not None and len(keys) >= 2:
        faster = fill(T, "verdict.claim.faster", **fastest) if fastest and key != "fails" else ""
        parts.append(fill(T, f"verdict.claim.all.{key}", faster=faster, delay=caveat,
                          names=(" nor the " if key == "fails" else " and the ").join(names)))
    else:
        claims = [fill(T, f"verdict.claim.{keys[a]}" if keys[a] else "verdict.claim.not_computed", name=a,
                       half=fill(T, f"verdict.half.{a}") if a in ACTUATORS else a) for a in names]
        parts.append(fill(T, "verdict.claim", claims="; ".join(claims), delay=caveat))
    return parts


def control_markdown(cat: pd.DataFrame, locus: pd.DataFrame | None, best, figures: dict | None = None,
                     settings: dict | None = None, delay: pd.DataFrame | None = None,
                     converged: dict | None = None) -> str:
    """Section "Oscillation control at the anchor and the counterweight (Edwards' claim)": the law, the gain locus
    of each actuator, the +40 km start, the counterweight changes, the sensor delay, the limits, the energy balance
    and the verdict on each actuator.

    Parameters
    ----------
    cat : pandas.DataFrame
        Run catalog (one row per run, thesis units) of any subset of :data:`CASES`; other rows are ignored.
        Optional columns :data:`RUN_SETTINGS` (each run's limits and whether its gain was its model's optimum).
    locus : pandas.DataFrame or None
        Closed-loop branches (``actuator``, ``gain``, ``mode``, ``period_h``, ``damping``, ``decay_rate_per_h``).
    best : pandas.DataFrame, dict or None
        The optimal gains, one row per actuator (``actuator``, ``best_gain``, ``period_h``, ``damping``,
        ``decay_rate_per_h``), or a mapping actuator -> gain.
    figures : dict of str to str, optional
        ``"damping"``, ``"controlled"`` -> the PNG's path relative to the report; a missing one is not embedded.
    settings : dict, optional
        The assumed ``max_stroke_km``, ``max_rate_m_s``, ``centering_h``; missing keys:
        :func:`reference_settings`.
    delay : pandas.DataFrame, optional
        The sensor-delay table (``actuator``, ``delay_s``, ``n_modes``, ``gain``, ``period_h``, ``damping``,
        ``decay_rate_per_h``, ``max_growth_per_h``, ``growth_period_min``).

    Returns
    -------
    str
    """
    if isinstance(best, Real):
        raise TypeError("control_markdown: best must be the per-actuator table (actuator, best_gain, ...) "
                        f"or a mapping actuator -> gain, not the single gain {best!r}")
    figures = figures or {}
    runs = cat[cat["case"].isin(CASES)] if "case" in cat else cat.iloc[:0]
    parts = [fill(T, "heading")]
    if runs.empty:
        return "\n\n".join(parts + [fill(T, "nothing")])
    s = reference_settings(runs, settings)
    bests = best_rows(best)
    recs = _records(runs, {a: r["best_gain"] for a, r in bests.items()}, s)
    first = runs.iloc[0]
    parts.append(fill(T, "intro", preset=first.get("preset", "—"), station_mass_t=_num(first, "station_mass_t"),
                      n_modes=first.get("n_modes"), method=first.get("method", "—"),
                      period_h=_num(first, "first_mode_period_h"), settled_km=SETTLED_KM,
                      zone_pct=100 * STROKE_ZONE, stages=SENSOR_STAGES, **s))
    parts += [fill(T, "locus.heading"), *_locus(locus, bests)]
    if "damping" in figures:
        parts.append(f"![closed-loop damping of the anchor and the counterweight against their gains]"
                     f"({figures['damping']})")
    parts += [fill(T, "offset.heading"), _offset(runs, recs)]
    offset = _rows(runs, "control_offset")
    if "controlled" in figures and not offset.empty:
        km = fmt(_num(offset.iloc[0], "initial_station_offset_km"), "{:+g}")
        parts.append(f"![station oscillation and the actuators' motion after the {km} km start]"
                     f"({figures['controlled']})")
    parts += [fill(T, "counterweight.heading"), _counterweight(runs, recs),
              fill(T, "delay.heading"), _delay(delay, recs),
              *([delay_markdown(converged, figures)] if converged else []),
              fill(T, "limits.heading"), _limits_section(recs),
              _energy(runs, recs), *transit_section(cat), fill(T, "verdict.heading"),
              *_verdict(recs, bests, delay, locus, converged)]
    return "\n\n".join(parts)
