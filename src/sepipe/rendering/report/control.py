"""Report section "Oscillation control at the anchor and the counterweight (Edwards' claim)" of
``report/STUDIES.md``: the entry point :func:`control_markdown`, which assembles the section, and the text on
the limits and the verdict.

The section words the records of the analysis on the run catalog of the cases control_offset and
control_counterweight (and control_transit, :mod:`.control_transit`; thesis units, the columns of
:mod:`sepipe.analysis.control_metrics`, plus the runs' own settings :data:`RUN_SETTINGS` where the caller read
them from the files, :func:`sepipe.rendering.control_figures.with_run_settings`), the closed-loop locus of each
actuator against its gain, the per-actuator optimal gains and the sensor-delay tables: the run records and
their classification (:mod:`sepipe.analysis.control_runs`), the verdict per actuator, the comparison of the
two and the claim (:mod:`sepipe.analysis.control_verdicts`: eliminates, reduces or fails, from each run at the
optimal gain with an ideal sensor and the assumed limits against the free run of the same case and
counterweight), the limits and the energy balance (:mod:`sepipe.analysis.control_limits`), the locus and the
delay table (:mod:`sepipe.analysis.locus_verdicts`, :mod:`sepipe.analysis.delay_verdicts`) and the converged
delay study (:mod:`sepipe.analysis.converged_delay_verdicts`). Its wording is ``templates/control.md``: this
module and its siblings only choose blocks by the records' keys and flags and format the numbers. A missing
case, locus, gain table, delay table or free run gives a "not computed" line.

The per-case run tables are in :mod:`.control_runs`, the gain locus and the sensor-delay table in
:mod:`.control_locus`; the public names of both are importable from here too.
"""
from __future__ import annotations

import math
from dataclasses import asdict
from numbers import Real

import pandas as pd

from ...analysis import control_limits as cl
from ...analysis import control_verdicts as cv
from ...analysis.control_metrics import SETTLED_KM
from ...analysis.control_runs import duration
from ...physics.control.actuator import SENSOR_STAGES, STROKE_ZONE
from ..markdown import fmt
from .control_locus import BARELY, CRITICAL, DELAY, LOCUS, MOVED, RESOLUTION, _delay, _locus  # noqa: F401
from .control_runs import (ACTUATORS, CASES, GAIN_TOLERANCE, HEAD, METRICS, RECORD, RUN_SETTINGS,  # noqa: F401
                           SAME, SETTINGS, T, TWIN_KEYS, _counterweight, _energy, _exceeded, _num, _offset,
                           _records, _rows, _settled, best_rows, default_settings, nominal, reference_settings)
from .control_delay import converged_caveat, delay_markdown
from .control_transit import transit_section
from .prose import fill, join

__all__ = ["ACTUATORS", "CASES", "RUN_SETTINGS", "best_rows", "control_markdown", "default_settings", "nominal",
           "reference_settings"]

# --- the limits --------------------------------------------------------------------------------------------
def _variant_text(v: cl.LimitVariant) -> str:
    what = fill(T, f"limits.{v.change}", stroke=v.stroke_limit, rate=v.rate_limit)
    verdict = fill(T, f"limits.{v.speed}", name=v.actuator, factor=v.factor)
    return fill(T, "limits.variant", verdict=verdict, what=what, run=v.run, ref=v.ref,
                ref_limits=f"{fmt(v.ref_stroke_limit, '{:g}')} km and {fmt(v.ref_rate_limit, '{:g}')} m/s",
                settled_km=SETTLED_KM, t=_settled(v.t, v.duration), t0=_settled(v.t0, v.ref_duration), a24=v.a24,
                a24_0=v.a24_0, a72=v.a72, a72_0=v.a72_0, stroke=v.stroke, stroke_0=v.stroke_0, rate=v.rate,
                rate_0=v.rate_0, power=v.power, power_0=v.power_0, rate_pct=v.rate_pct, stroke_pct=v.stroke_pct)


def _limits_section(recs: pd.DataFrame) -> str:
    rec = cl.limits(recs)
    if rec is None:
        return fill(T, "limits.not_computed")
    variant_text = " ".join(_variant_text(v) for v in rec.variants) or fill(T, "limits.no_variants")
    if rec.n_hit:
        at_limits = (fill(T, "limits.clipped.at_limits", n_nominal=rec.n_nominal_hit, n_all=rec.n_nominal,
                          runs=", ".join(rec.nominal_hit), pct=rec.nominal_pct) if rec.n_nominal_hit else "")
        clipped = fill(T, "limits.clipped", n_hit=rec.n_hit, n=rec.n, worst=rec.worst, worst_pct=rec.worst_pct,
                       worst_stroke_pct=rec.worst_stroke_pct, at_limits=at_limits)
    else:
        clipped = fill(T, "limits.clipped.none", n=rec.n)
    beyond = (fill(T, "limits.beyond.some", runs=join(T, "limits.beyond.run",
                                                      [{"name": name, "what": _exceeded(*flags)}
                                                       for name, *flags in rec.beyond]))
              if rec.beyond else fill(T, "limits.beyond.none"))
    return fill(T, "limits.text", variants=variant_text, clipped=clipped, beyond=beyond)


# --- the verdict -------------------------------------------------------------------------------------------
def _verdict_actuator(v: cv.ActuatorVerdict) -> str:
    """The paragraph of the verdict on one actuator."""
    if v.key is None:
        return fill(T, "verdict.not_computed", name=v.name)
    never = fill(T, "verdict.never", k=v.n_never) if v.n_never else ""
    speed = (fill(T, "verdict.settle" if math.isfinite(v.tau) else "verdict.settle.no_tau", tau=v.tau, t_lo=v.t_lo,
                  t_hi=v.t_hi, p_lo=v.p_lo, p_hi=v.p_hi, settled_km=SETTLED_KM, never=never)
             if v.t_lo is not None else fill(T, "verdict.never_all", settled_km=SETTLED_KM))
    cost = fill(T, "verdict.cost", stroke=v.stroke, stroke_run=v.stroke_run, rate=v.rate, rate_run=v.rate_run,
                power=v.power, power_run=v.power_run,
                work=fill(T, "verdict.work.out" if v.work_out else "verdict.work", name=v.name, work_lo=v.work_lo,
                          work_hi=v.work_hi))
    clipped = (fill(T, "verdict.clipped", runs=join(T, "verdict.clipped.run",
                                                    [{"name": n, "pct": pct} for n, pct in v.clipped], sep=", "))
               if v.clipped else fill(T, "verdict.clipped.none"))
    others = ""
    if v.others:
        records = [{"name": n, "gain": g, "ratio": ratio, "t": _settled(t, d)} for n, g, ratio, t, d in v.others]
        others = fill(T, "verdict.others.slower" if v.others_slower else "verdict.others",
                      runs=join(T, "verdict.other", records))
    runs = fill(T, "verdict.runs", n=v.n, runs=", ".join(v.runs), r24_lo=v.r24_lo, r24_hi=v.r24_hi, r72_lo=v.r72_lo,
                r72_hi=v.r72_hi, free72_lo=v.free72_lo, free72_hi=v.free72_hi, a72_lo=v.a72_lo, a72_hi=v.a72_hi)
    return fill(T, f"verdict.{v.key}", name=v.name, runs=runs, eliminated_pct=100 * cv.ELIMINATED,
                damped_pct=100 * cv.DAMPED, settled_km=SETTLED_KM, speed=speed, cost=cost, clipped=clipped,
                others=others)


def _compare(c: cv.Comparison | None) -> str:
    """The paragraph comparing the two actuators' nominal runs after the same start ("" without)."""
    if c is None:
        return ""
    if c.same:
        return fill(T, "verdict.compare.same", offset_km=c.offset_km, t=c.t_fast)
    fields = asdict(c)
    fields.update(slowest=fill(T, "verdict.compare.slowest", **c.slowest) if c.slowest else "",
                  **{k: fill(T, getattr(c, k)) for k in ("stroke_cmp", "rate_cmp", "power_cmp")})
    return fill(T, "verdict.compare", **fields)


def _delay_caveat(d: cv.DelayCaveat | None) -> str:
    if d is None:
        return ""
    if d.grows:
        fast_text = ("" if d.fast_delay is None else
                     fill(T, "verdict.delay.fast", delay=d.fast_delay, duration_h=d.duration_h))
        return fill(T, "verdict.delay", delay=d.delay, n=d.n, fast=fast_text)
    return fill(T, "verdict.delay.none", delay=d.delay)


def _verdict(recs: pd.DataFrame, bests: dict, delay, locus=None, converged: dict | None = None) -> list[str]:
    rec = cv.verdict(recs, bests, locus)
    parts = [_verdict_actuator(v) for v in rec.actuators]
    compare = _compare(rec.comparison)
    if compare:
        parts.append(compare)
    caveat = converged_caveat(converged) or _delay_caveat(cv.delay_caveat(delay, duration(recs)))
    names = [v.name for v in rec.actuators]
    key, c = rec.common, rec.comparison
    if key is not None:
        faster = (fill(T, "verdict.claim.faster", fast=c.fast, slow=c.slow, factor=c.factor)
                  if c is not None and not c.same and key != "fails" else "")
        parts.append(fill(T, f"verdict.claim.all.{key}", faster=faster, delay=caveat,
                          names=(" nor the " if key == "fails" else " and the ").join(names)))
    else:
        claims = [fill(T, f"verdict.claim.{v.key}" if v.key else "verdict.claim.not_computed", name=v.name,
                       half=fill(T, f"verdict.half.{v.name}") if v.name in ACTUATORS else v.name)
                  for v in rec.actuators]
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
