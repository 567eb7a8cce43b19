"""The verdicts of the section "Where the published numbers come from: the printed equations" of
``report/REPRODUCTION.md`` as plain records (:mod:`sepipe.rendering.report.printed` words them): how each
reading of the thesis' printed equations misses the published numbers (rule ``compute_printed_variant``), and
which of the competing stiff-upper-ribbon explanations the published numbers tell apart
(:func:`sepipe.forensics.explanations.explanation_scores`, ``data/report/printed_explanation_scores.csv``).

Units are the score columns': RMS deviations in % (periods, Table 4.4 amplitudes) or km (Table 4.2
amplitudes), the upper-ribbon amplitude in km, changes of T_1 with N in %. Explanations are named by
``(family, explanation, parameter)`` labels; the analysis does not import the forensics package (its code is
not an input of rule make_report), so its family names are repeated here.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass

import numpy as np
import pandas as pd

from . import published
from .tables import deviation_pct
from .verdicts import deviation

__all__ = ["LITERAL_FAMILY", "MATCH_AMPLITUDE_KM", "MATCH_PERIOD_PP", "N_DISTINCT_PP", "REFERENCE_FAMILY",
           "SINGLE_OUT_MARGIN", "TABLE_COLUMNS", "Explanations", "PrintedComparison", "comparison",
           "discrimination", "explanations"]

# Families of sepipe.forensics.explanations (its LITERAL_FAMILY and reference)
LITERAL_FAMILY = "printed index"
REFERENCE_FAMILY = "reference"
# An explanation "fits" when its Table 4.1 T_s RMS is within MATCH_PERIOD_PP percentage points of the literal
# index's (the independent review's criterion) and its Table 4.2 A_s RMS within MATCH_AMPLITUDE_KM of it.
MATCH_PERIOD_PP = 0.25
MATCH_AMPLITUDE_KM = 0.25
# The change of T_1 with N singles out the literal index only if it differs from every other fitting
# explanation's by more than this (percentage points).
N_DISTINCT_PP = 0.25
TS41, TS44, AS42, AS44, AUP = "T_s 4.1 RMS %", "T_s 4.4 RMS %", "A_s 4.2 RMS km", "A_s 4.4 RMS %", "A_up 50 t km"
# A published number singles out the literal index when the literal index misses it by less than every other
# fitting explanation does, by this margin (the RMS columns: the RMS itself; A_up: |A_up - published|, km),
# with the label the verdict names it by.
SINGLE_OUT_MARGIN = {TS41: (0.25, "Table 4.1's periods"), TS44: (0.25, "Table 4.4's periods"),
                     AS42: (0.25, "Table 4.2's amplitudes"), AS44: (1.0, "Table 4.4's amplitudes"),
                     AUP: (0.01, "the upper-ribbon amplitude at 50 t")}
TABLE_COLUMNS = (TS41, TS44, AS42, AS44, AUP)  # the score columns of Explanations.rows, in order
_CHANGE = re.compile(r"^T_1 change N = (\d+) -> (\d+) %$")
_RMS_N = re.compile(r"^T_1 4\.1 RMS % N = (\d+)$")


def _rms_pct(df: pd.DataFrame, quantity: str) -> float:
    """RMS of the deviation from the published values (%) of one quantity."""
    d = df[df["quantity"] == quantity]
    return float(np.sqrt(np.mean(pd.Series(deviation_pct(d["value"], d["published"]), index=d.index) ** 2)))


@dataclass(frozen=True)
class PrintedComparison:
    """Each reading of the printed equations beside the published numbers: ``hypotheses`` (the corrected
    system first, the literal reading second), the RMS deviation of the dominant T_s from the published
    periods (%) of the literal and the corrected reading, and ``rows``: (case, quantity, published value,
    cells), a cell per hypothesis: (value, deviation %) or None where that hypothesis has no finite value."""
    hypotheses: tuple
    rms_literal_pct: float
    rms_corrected_pct: float
    rows: tuple


def comparison(forensic: pd.DataFrame | None) -> PrintedComparison | None:
    """From the table of rule ``compute_printed_variant`` (columns hypothesis, quantity, case, value,
    published); None without one."""
    if forensic is None or forensic.empty:
        return None
    hyps = tuple(dict.fromkeys(forensic["hypothesis"]))
    rows = []
    for (quantity, case), grp in forensic.groupby(["quantity", "case"], sort=False):
        vals = grp.set_index("hypothesis")["value"]
        pub_v = float(grp["published"].iloc[0])
        values = [float(vals.get(h, math.nan)) for h in hyps]
        rows.append((case, quantity, pub_v,
                     tuple((v, deviation(v, pub_v)) if math.isfinite(v) else None for v in values)))
    return PrintedComparison(
        hypotheses=hyps, rows=tuple(rows),
        rms_literal_pct=_rms_pct(forensic[forensic["hypothesis"] == hyps[1]], "T_s dominant (h)"),
        rms_corrected_pct=_rms_pct(forensic[forensic["hypothesis"] == hyps[0]], "T_s dominant (h)"))


def _n_columns(sc: pd.DataFrame, pattern: re.Pattern) -> dict[int, str]:
    """N -> column of the scores matching ``pattern`` (N: its last group), sorted by N."""
    out = {int(m.groups()[-1]): c for c in sc.columns if (m := pattern.match(str(c)))}
    return dict(sorted(out.items()))


def _n0(sc: pd.DataFrame) -> int | None:
    """The N of the runs (the ``n0`` of ``T_1 change N = n0 -> n %``), None without such columns."""
    return next((int(m.group(1)) for c in sc.columns if (m := _CHANGE.match(str(c)))), None)


def _span(x: pd.Series, name: str) -> dict[str, float]:
    """``{name}_lo``, ``{name}_hi``: min and max of the finite values of ``x`` (NaN if there are none)."""
    x = x[np.isfinite(x)]
    lo, hi = (float(x.min()), float(x.max())) if len(x) else (math.nan, math.nan)
    return {f"{name}_lo": lo, f"{name}_hi": hi}


def _members(sc: pd.DataFrame) -> tuple:
    """(family, explanation, parameter) of each row of ``sc``, in order."""
    return tuple((str(f), str(e), str(p)) for f, e, p in zip(sc["family"], sc["explanation"], sc["parameter"]))
def discrimination(sc: pd.DataFrame) -> dict:
    """What the published numbers tell apart, from the scores of the competing explanations.

    Parameters
    ----------
    sc : pandas.DataFrame
        :func:`sepipe.forensics.explanations.explanation_scores`; one row has family :data:`LITERAL_FAMILY`.

    Returns
    -------
    dict
        ``period_fits`` (bool Series: T_s 4.1 RMS within :data:`MATCH_PERIOD_PP` of the literal index's),
        ``fits`` (and A_s 4.2 RMS within :data:`MATCH_AMPLITUDE_KM` of it), ``literal`` (its row),
        ``closest_upper`` (the fitting row closest to the published 50 t upper amplitude, None if none),
        ``closest_other_upper`` (the same among the fitting rows other than the literal index),
        ``n_change`` (N -> (min, max) over the fitting rows of the change of T_1 from the runs' N (%), and
        the literal index's), ``n_distinct`` (the literal's change differs from every other fitting row's
        by more than :data:`N_DISTINCT_PP` at some N above the runs'), ``singled_out`` (the published numbers that the
        literal index misses by less than every other fitting row, by :data:`SINGLE_OUT_MARGIN`, and "the
        change with N" if ``n_distinct``).
    """
    is_lit = sc["family"] == LITERAL_FAMILY
    lit = sc[is_lit].iloc[0]
    period_fits = sc[TS41] <= lit[TS41] + MATCH_PERIOD_PP
    fits = period_fits & (sc[AS42] <= lit[AS42] + MATCH_AMPLITUDE_KM)
    fit, others = sc[fits], sc[fits & ~is_lit]
    up_dev = (sc[AUP] - published.UPPER_AMPLITUDE_50T_KM).abs()
    closest = sc.loc[up_dev[fits].idxmin()] if up_dev[fits].notna().any() else None
    closest_other = sc.loc[up_dev[others.index].idxmin()] if up_dev[others.index].notna().any() else None
    n_change, distinct, n0 = {}, False, _n0(sc)
    for n, col in _n_columns(sc, _CHANGE).items():
        x = fit[col][np.isfinite(fit[col])]
        n_change[n] = (float(x.min()) if len(x) else math.nan, float(x.max()) if len(x) else math.nan,
                       float(lit[col]))
        if n0 is not None and n > n0:  # the thesis' claim: converged from N = 5 on
            distinct |= bool(len(others)) and float((others[col] - lit[col]).abs().min()) > N_DISTINCT_PP
    singled = []
    for col, (margin, name) in SINGLE_OUT_MARGIN.items():
        miss = up_dev if col == AUP else sc[col]
        if not len(others) or float(miss[lit.name]) + margin < float(miss[others.index].min()):
            singled.append(name)
    if distinct:
        singled.append("the change with N")
    return dict(period_fits=period_fits, fits=fits, literal=lit, closest_upper=closest,
                closest_other_upper=closest_other, n_change=n_change, n_distinct=distinct, singled_out=singled)




@dataclass(frozen=True)
class Explanations:
    """What the published numbers tell apart among the competing explanations (:func:`explanations`).

    Counts: ``n_total`` explanations, ``n_fit_periods`` fit Table 4.1's periods, ``n_fit`` fit periods and
    amplitudes (:data:`MATCH_PERIOD_PP`, :data:`MATCH_AMPLITUDE_KM`). ``literal``: the literal index's scores
    by :data:`TABLE_COLUMNS`. ``best``/``best_ts``: the closest fit of Table 4.1 (label, RMS %; None/NaN if no
    finite RMS). Members (``(family, explanation, parameter)``): ``missing`` (periods do not fit),
    ``amplitudes_excluded`` (periods fit, amplitudes do not), ``excluded`` (do not fit, reference left out).
    ``spans``: min and max (``<name>_lo``, ``<name>_hi``) of ``period_ts``, ``period_cw`` (T_s RMS on Tables 4.1
    and 4.4 over the period fits), ``missing_ts``, ``excluded_a42``, and over the fits ``a42``, ``a44``, ``up``,
    ``ts``. Upper-ribbon amplitude at 50 t: ``published_up`` (km), ``closest``/``closest_value`` (the fitting
    explanation nearest it), ``upper_singled`` (it singles out the literal index), ``stiffer`` (the literal
    index's is above the published, so the published points to a less stiff upper ribbon);
    ``literal_closest`` (the nearest is the literal index or ties with it) and ``shown``/``shown_value`` (the
    explanation to set against the literal index: the nearest other one if so, else the nearest). Change of
    T_1 with N: the runs' ``n0``, the larger ``later`` N, ``n_change`` (N -> (lo, hi over the fits, literal's)
    %), ``n_distinct``. ``ref_ts``: the reference's T_s RMS (%). ``singled_out``: the labels of the published
    numbers that single out the literal index. ``rms_n_max``: the largest N with a T_1 RMS column. ``rows``:
    (explanation, periods fit, periods and amplitudes fit, :data:`TABLE_COLUMNS` scores, T_1 RMS at
    ``rms_n_max`` if any, T_1 change at each ``later`` N).
    """
    n_total: int
    n_fit_periods: int
    n_fit: int
    literal: dict
    best: str | None
    best_ts: float
    missing: tuple
    amplitudes_excluded: tuple
    excluded: tuple
    spans: dict
    published_up: float
    closest: str | None
    closest_value: float
    upper_singled: bool
    stiffer: bool
    literal_closest: bool
    shown: str | None
    shown_value: float
    n0: int | None
    later: tuple
    n_change: dict
    n_distinct: bool
    ref_ts: float
    singled_out: tuple
    rms_n_max: int | None
    rows: tuple


def explanations(sc: pd.DataFrame | None) -> Explanations | None:
    """The verdicts from the scores of the competing explanations; None without scores or without a row of
    family :data:`LITERAL_FAMILY`."""
    if sc is None or sc.empty or not (sc["family"] == LITERAL_FAMILY).any():
        return None
    sc = sc.reset_index(drop=True)
    d = discrimination(sc)
    lit, fits, n0 = d["literal"], d["fits"], _n0(sc)
    fit, ref = sc[fits], sc[sc["family"] == REFERENCE_FAMILY]
    no_period, no_amp = sc[~d["period_fits"]], sc[d["period_fits"] & ~fits]
    has_best = bool(sc[TS41].notna().any())
    best = sc.loc[sc[TS41].idxmin()] if has_best else None
    spans = {**_span(sc.loc[d["period_fits"], TS41], "period_ts"), **_span(sc.loc[d["period_fits"], TS44], "period_cw"),
             **_span(no_period[TS41], "missing_ts"), **_span(no_amp[AS42], "excluded_a42"),
             **_span(fit[AS42], "a42"), **_span(fit[AS44], "a44"), **_span(fit[AUP], "up"), **_span(fit[TS41], "ts")}
    c, o = d["closest_upper"], d["closest_other_upper"]
    lit_closest = c is not None and (c.name == lit.name or c[AUP] == lit[AUP])  # the literal index, or a tie
    shown = o if lit_closest else c
    rms_n = _n_columns(sc, _RMS_N)
    change = {n: col for n, col in _n_columns(sc, _CHANGE).items() if n0 is not None and n > n0}
    extra = ([rms_n[max(rms_n)]] if rms_n else []) + list(change.values())
    rows = tuple((r["explanation"], bool(d["period_fits"][i]), bool(fits[i]),
                  tuple(r[col] for col in TABLE_COLUMNS + tuple(extra))) for i, r in sc.iterrows())
    return Explanations(
        n_total=len(sc), n_fit_periods=int(d["period_fits"].sum()), n_fit=int(fits.sum()),
        literal={col: lit[col] for col in TABLE_COLUMNS}, best=None if best is None else best["explanation"],
        best_ts=math.nan if best is None else best[TS41], missing=_members(no_period),
        amplitudes_excluded=_members(no_amp), excluded=_members(sc[~fits & (sc["family"] != REFERENCE_FAMILY)]),
        spans=spans, published_up=published.UPPER_AMPLITUDE_50T_KM,
        closest=None if c is None else c["explanation"], closest_value=math.nan if c is None else c[AUP],
        upper_singled=SINGLE_OUT_MARGIN[AUP][1] in d["singled_out"],
        stiffer=bool(lit[AUP] > published.UPPER_AMPLITUDE_50T_KM), literal_closest=bool(lit_closest),
        shown=None if shown is None else shown["explanation"], shown_value=math.nan if shown is None else shown[AUP],
        n0=n0, later=tuple(sorted(change)), n_change=d["n_change"], n_distinct=bool(d["n_distinct"]),
        ref_ts=float(ref[TS41].iloc[0]) if len(ref) else math.nan, singled_out=tuple(d["singled_out"]),
        rms_n_max=max(rms_n) if rms_n else None, rows=rows)
