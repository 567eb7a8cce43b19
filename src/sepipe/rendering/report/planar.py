"""Report section "The ribbon in the equatorial plane" of ``report/STUDIES.md`` (issue 12): :func:`planar_markdown`.

Inputs: the run catalog of the planar cases (:mod:`sepipe.analysis.planar_metrics`' columns, thesis units), the
mode-convergence and period tables of :mod:`sepipe.analysis.planar_study`, and figure paths relative to the report.
The numbers and verdicts (convergence, extremes, ratios) are the records of :mod:`sepipe.analysis.planar_verdicts`;
this module only words them with ``templates/planar.md`` and lays out their tables. The checks quoted in the
head are the tests' measured agreement (tests/test_planar*.py). A missing case gives a "not computed" line in
its place.
"""
from __future__ import annotations

from dataclasses import asdict

import pandas as pd

from ...analysis import planar_verdicts as pv
from ..markdown import fmt, md_table
from .prose import fill

T = "planar"
MISSING = "_Not computed: case {} is not in the catalog._"


def _cells(rows, specs) -> list[list[str]]:
    """Table rows of numbers as cells: ``specs[k]`` formats column k (None: an ``int``, which md_table aligns
    right; "": the value as it is, a label)."""
    return [[(int(v) if s is None else v if s == "" else fmt(v, s)) for v, s in zip(row, specs)]
            for row in rows]


def modes_text(periods: pd.DataFrame, conv: pd.DataFrame, station_t: float) -> str:
    rec = pv.mode_periods(periods, station_t)
    if rec is None:
        return "_Not computed: no period table row for the baseline station._"
    text = fill(T, "modes", **asdict(rec))
    c = pv.pendulum_convergence(conv)
    if c is not None:
        text += "\n\n" + fill(T, "modes_convergence", **asdict(c))
        text += "\n\n" + md_table(["N or elements per segment", "pendulum (h), legendre_log", "pendulum (h), FEM"],
                                  _cells(c.rows, (None, "{:.6f}", "{:.6f}")))
    finest = pv.finest_modes(conv)
    if finest:
        text += "\n\n" + md_table(["mode", "character", "plane", "period (h)"],
                                  _cells(finest, (None, "", "", "{:.4f}")))
    return text


def libration_convergence_text(cat: pd.DataFrame) -> str:
    rec = pv.libration_convergence(cat)
    if rec is None:
        return MISSING.format("planar_convergence")
    rows = _cells(rec.rows, (None, "{:.5f}", "{:.5f}", "{:.2e}", "{:.1e}", "{:.1f}"))
    return fill(T, "libration_convergence", **asdict(rec)) + "\n\n" + md_table(
        ["N", "peak libration (deg)", "residual pendulum libration (deg)", "energy balance",
         "angular-momentum balance", "along-track peak (km)"], rows)


def transit_time_text(cat: pd.DataFrame) -> str:
    rec = pv.transit_time(cat)
    if rec is None:
        return MISSING.format("planar_transit_time")
    rows = _cells(rec.rows, ("{:g}", "{:.2f}", "{:.4f}", "{:.4f}", "{:.4f}"))
    return fill(T, "transit_time", **asdict(rec)) + "\n\n" + md_table(
        ["speed (km/h)", "transit / pendulum period", "peak libration (deg)", "residual, station (deg)",
         "residual, counterweight (deg)"], rows)


def mass_text(cat: pd.DataFrame) -> str:
    rec = pv.mass_linearity(cat)
    if rec is None:
        return MISSING.format("planar_transit_mass")
    rows = _cells(rec.rows, ("{:g}", "{:.4f}", "{:.4f}", "{:.1f}"))
    return fill(T, "mass", **asdict(rec)) + "\n\n" + md_table(
        ["climber (t)", "peak libration (deg)", "residual, station (deg)", "along-track peak (km)"], rows)


def pair_text(cat: pd.DataFrame) -> str:
    rec = pv.pair_phasing(cat)
    if rec is None:
        return MISSING.format("planar_pair")
    rows = _cells(rec.rows, ("{:g}", "{:.3f}", "{:.4f}", "{:.4f}"))
    return fill(T, "pair", **asdict(rec)) + "\n\n" + md_table(
        ["second departure (h)", "/ pendulum period", "peak libration (deg)", "residual, station (deg)"], rows)


def masses_text(cat: pd.DataFrame, periods: pd.DataFrame) -> str:
    rec = pv.mass_periods(cat, periods)
    if rec is None:
        return "_Not computed: no period table._"
    heads = ["pendulum (h)", "rigid estimate (h)", "out-of-plane pendulum (h)", "first longitudinal, planar (h)",
             "first longitudinal, radial-only (h)"]
    specs = ("{:g}", *["{:.3f}"] * len(pv.PERIOD_COLUMNS), "{:.4f}")
    out = [fill(T, "masses", **asdict(rec))]
    for rows, head in ((rec.station_rows, "station (t)"), (rec.counterweight_rows, "counterweight scale")):
        if not rows:
            out.append(f"_Not computed: no {head} rows in the period table._")
            continue
        out.append(md_table([head, *heads, "residual libration of the climb (deg)"], _cells(rows, specs)))
    return "\n\n".join(out)


def budget_text(cat: pd.DataFrame) -> str:
    """The angular-momentum budget over the planar climbs at the study's resolution
    (:func:`sepipe.analysis.planar_verdicts.budget`)."""
    rec = pv.budget(cat)
    if rec is None:
        return "_Not computed: no planar climb in the catalog._"
    return fill(T, "budget", **asdict(rec))


def planar_markdown(cat: pd.DataFrame, conv: pd.DataFrame, periods: pd.DataFrame, figures: dict,
                    preset: str = "consistent", station_t: float = 200.0) -> str:
    """The planar section: head, modes, convergence, climbs, masses, budget, with the figures."""
    fig = lambda name, alt: f"![{alt}]({figures[name]})" if name in figures else ""  # noqa: E731
    parts = [fill(T, "head", preset=preset, station=station_t), modes_text(periods, conv, station_t),
             libration_convergence_text(cat), fig("libration", "libration during and after climbs"),
             transit_time_text(cat), mass_text(cat), pair_text(cat), fig("residual", "residual libration"),
             masses_text(cat, periods), fig("periods", "planar periods against masses"), budget_text(cat)]
    return "\n\n".join(p for p in parts if p)
