"""Report section "Moving climbers (thesis 5.2)" and the document ``report/STUDIES.md`` that holds it.

The section words the records of :mod:`sepipe.analysis.transit_verdicts` (fits, extremes, ratios, validity and
the other verdicts on the run catalog of the five transit cases, thesis units) with ``templates/transit.md``
and lays out their tables. Every number in the text comes from the catalog, except the spin rate Omega of the
Coriolis estimate and the ground tension of the slack estimate, which come from the preset's composed config
(:mod:`.presets`). A case missing from the catalog gives a "not computed" line.
"""
from __future__ import annotations

from dataclasses import asdict

import pandas as pd

from ...analysis import transit_drive as td
from ...analysis import transit_verdicts as tv
from ...analysis.catalog_rows import case_rows as _rows
from ..markdown import fmt, md_table
from .presets import ground_tension, spin_rate
from .prose import fill

__all__ = ["ground_tension", "spin_rate", "studies_report", "transit_markdown"]

T = "transit"


def _km(x) -> str:
    return fmt(x, "{:.3f}")


def _flag(x: bool) -> str:
    return "yes" if x else "no"


def _speed(cat: pd.DataFrame) -> str:
    rec = tv.speed(cat)
    if rec is None:
        return fill(T, "not_computed", case="transit_speed")
    fields = asdict(rec)
    fields.update(law=fill(T, f"law.{rec.law}"), slow=fill(T, "speed.slow") if rec.slow else "")
    rows = [[fmt(v, "{:g}"), fmt(trip, "{:.1f}"), fmt(p, "{:.1f}"), _km(peak), _km(res), _km(per), _km(disp),
             fmt(power, "{:.0f}")] for v, trip, p, peak, res, per, disp, power in rec.rows]
    return fill(T, "speed.text", **fields) + "\n\n" + md_table(
        ["speed (km/h)", "trip (h)", "trip / T_1", "peak (km)", "residual (km)", "residual per 100 km/h (km)",
         "largest station displacement (km)", "drive peak power (kW)"], rows)


def _mass(cat: pd.DataFrame) -> str:
    g = _rows(cat, "transit_mass")
    rec = tv.mass(cat, ground_tension(g["preset"].iloc[0] if "preset" in g else None) if len(g) else None)
    if rec is None:
        return fill(T, "not_computed", case="transit_mass")
    validity = (fill(T, "mass.validity", mass_bad=rec.mass_bad, n_bad=rec.n_bad, n=rec.n) if rec.n_bad
                else fill(T, "mass.validity.all", n=rec.n))
    flags = {name: fill(T, f"flag.{name}.at", mass=at) if at is not None else fill(T, f"flag.{name}.never")
             for name, at in (("slack", rec.slack_at), ("stress", rec.stress_at))}
    reason = ("" if rec.slack_mass_t is None else
              fill(T, "slack.reason", tension_kN=rec.slack_tension_kN, mass_t=rec.slack_mass_t))
    fields = asdict(rec)
    fields.update(law=fill(T, f"law.{rec.law}"), validity=validity, stress=flags["stress"],
                  slack=" ".join(x for x in (flags["slack"], reason) if x))
    rows = [[fmt(m, "{:g}"), _km(peak), _km(res), _km(per), fmt(ratio, "{:.4f}"), _flag(slack), _flag(stress),
             _flag(valid)] for m, peak, res, per, ratio, slack, stress, valid in rec.rows]
    return fill(T, "mass.text", **fields) + "\n\n" + md_table(
        ["mass (kg)", "peak (km)", "residual (km)", "residual per tonne (km)", "max stress / design",
         "ribbon slack", "stress exceeded", "valid"], rows)


def _upper(cat: pd.DataFrame) -> str:
    rec = tv.upper(cat)
    if rec is None:
        return fill(T, "not_computed", case="transit_upper")
    work = (fill(T, "work.signs", work_up=rec.work_up, work_down=rec.work_down) if rec.braking
            else fill(T, "work.plain", work=list(rec.works)))
    fields = dict(asdict(rec), work=work)
    text = fill(T, "upper.text" if rec.grounded else "upper.text.no_ground", **fields)
    rows = [[member, fmt(start, "{:.0f}"), fmt(end, "{:.0f}"), fmt(trip, "{:.1f}"), _km(peak), _km(res),
             fmt(force, "{:.3f}"), fmt(w, "{:+.2f}")] for member, start, end, trip, peak, res, force, w in rec.rows]
    return text + "\n\n" + md_table(["member", "from s (km)", "to s (km)", "trip (h)", "peak (km)",
                                     "residual (km)", "drive peak force (kN)", "drive work (GJ)"], rows)


def _departure(cat: pd.DataFrame) -> str:
    rec = tv.departure(cat)
    if rec is None:
        return fill(T, "not_computed", case="transit_departure")
    single = (fill(T, "departure.single", single_km=rec.single_km, spread_ratio=rec.spread_ratio, step=rec.step)
              if rec.single_km is not None else fill(T, "departure.no_single"))
    text = fill(T, "departure.text", **dict(asdict(rec), single=single))
    rows = [[fmt(d, "{:.3f}"), fmt(p, "{:.3f}"), _km(peak), _km(res)] for d, p, peak, res in rec.rows]
    return text + "\n\n" + md_table(["departure (h)", "departure / T_1", "peak (km)", "residual (km)"], rows)


def _pair(cat: pd.DataFrame) -> str:
    rec = tv.pair(cat)
    if rec is None:
        return fill(T, "not_computed", case="transit_pair")
    single = (fill(T, "pair.single", single_km=rec.single_km, ratio_lo=rec.ratio_lo, ratio_hi=rec.ratio_hi)
              if rec.has_single else fill(T, "pair.no_single"))
    text = fill(T, "pair.text", **dict(asdict(rec), single=single))
    if rec.half_period:
        text += " " + fill(T, "pair.half_period")
    rows = [[fmt(s, "{:.3f}"), fmt(p, "{:.2f}"), _km(peak), _km(res), fmt(ratio, "{:.2f}")]
            for s, p, peak, res, ratio in rec.rows]
    return text + "\n\n" + md_table(["spacing (h)", "spacing / T_1", "peak (km)", "residual (km)",
                                     "residual / one climber's"], rows)


def _drive(runs: pd.DataFrame) -> str:
    rec = td.drive(runs)
    reference = "" if rec.reference is None else fill(T, "drive.reference", **rec.reference)
    text = fill(T, "drive.text", **dict(asdict(rec), reference=reference))
    rows = [[case, str(n), fmt(force, "{:.2f}"), fmt(power, "{:.0f}"), f"{fmt(lo, '{:+.2f}')} .. {fmt(hi, '{:+.2f}')}"]
            for case, n, force, power, lo, hi in rec.rows]
    return text.strip() + "\n\n" + md_table(["case", "runs", "largest peak force (kN)", "largest peak power (kW)",
                                             "work (GJ, least .. most)"], rows)


def _limits(runs: pd.DataFrame, omega: float, omega_from: str) -> str:
    rec = td.coriolis_limit(runs, omega)
    if rec is None:
        return fill(T, "limits.no_run", omega=omega, omega_from=omega_from)
    return fill(T, "limits.text", omega=omega, omega_from=omega_from, **asdict(rec))


CASES = ("transit_speed", "transit_mass", "transit_upper", "transit_departure", "transit_pair")
SUBSECTIONS = (("speed", _speed, "timeline"), ("mass", _mass, "stress"), ("upper", _upper, None),
               ("departure", _departure, None), ("pair", _pair, "amplitude"))
CAPTIONS = {"timeline": "station and climbers against time, speed sweep",
            "stress": "ribbon stress during the heaviest transit without a flag",
            "amplitude": "peak and residual oscillation of the five studies"}


def transit_markdown(cat: pd.DataFrame, figures: dict | None = None, omega_rad_s: float | None = None) -> str:
    """Section "Moving climbers (thesis 5.2)": speed, mass, upper ribbon, departure phase, pair spacing.

    Parameters
    ----------
    cat : pandas.DataFrame
        Run catalog (one row per run, thesis units) of any subset of the five transit cases; other rows are
        ignored.
    figures : dict of str to str, optional
        ``"timeline"``, ``"amplitude"``, ``"stress"`` -> the PNG's path relative to the report; a missing
        figure is not embedded.
    omega_rad_s : float, optional
        Spin rate (rad/s) of the Coriolis estimate; default: the catalog's preset (:func:`spin_rate`).

    Returns
    -------
    str
    """
    figures = figures or {}
    runs = cat[cat["case"].isin(CASES)] if "case" in cat else cat.iloc[:0]
    parts = [fill(T, "heading")]
    if runs.empty:
        return "\n\n".join(parts + [fill(T, "nothing")])
    first = runs.iloc[0]
    parts.append(fill(T, "intro", preset=first.get("preset", "—"), station_mass_t=first.get("station_mass_t"),
                      n_modes=first.get("n_modes"), method=first.get("method", "—"),
                      period_h=first.get("first_mode_period_h")))
    for name, section, figure in SUBSECTIONS:
        parts += [fill(T, f"{name}.heading"), section(runs)]
        # a figure beside its case's numbers; the amplitude summary whichever cases there are
        if figure in figures and (figure == "amplitude" or not _rows(runs, f"transit_{name}").empty):
            parts.append(f"![{CAPTIONS[figure]}]({figures[figure]})")
    omega, omega_from = ((omega_rad_s, "given") if omega_rad_s is not None
                         else spin_rate(first.get("preset")))
    parts += [fill(T, "drive.heading"), _drive(runs), fill(T, "energy", **asdict(td.energy(runs))),
              fill(T, "limits.heading"), _limits(runs, omega, omega_from)]
    return "\n\n".join(parts)


def studies_report(cat: pd.DataFrame, figures: dict | None = None, extra_sections: list[str] = ()) -> str:
    """The whole ``report/STUDIES.md``: its head, the transit section, then the later studies' sections.

    Parameters
    ----------
    cat : pandas.DataFrame
        Run catalog of the studies' cases.
    figures : dict of str to str, optional
        Figure name -> path relative to ``report/`` (see :func:`transit_markdown`).
    extra_sections : sequence of str, optional
        Markdown sections appended after the transit section, in order (e.g.
        :func:`sepipe.rendering.report.control.control_markdown`).

    Returns
    -------
    str
    """
    return "\n\n".join([fill(T, "studies.head"), transit_markdown(cat, figures), *extra_sections]) + "\n"
