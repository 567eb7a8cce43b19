"""Report section "Where the published numbers come from: the printed equations": which reading of the
thesis' section 3.3 gives the published numbers (rule ``compute_printed_variant``), and which of the competing
stiff-upper-ribbon explanations the published numbers tell apart (:mod:`sepipe.forensics.explanations`),
worded by ``templates/printed.md``."""
from __future__ import annotations

import math
import re

import numpy as np
import pandas as pd

from ...analysis import published
from ...analysis.tables import deviation_pct
from ...analysis.verdicts import deviation
from ..markdown import NOT_APPLICABLE, fmt, md_table
from .prose import fill

__all__ = ["discrimination", "explanations_markdown", "printed_markdown"]

T = "printed"

# Families of sepipe.forensics.explanations (its LITERAL_FAMILY and reference): the report does not import the
# forensics package, whose code is not an input of rule make_report.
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
# fitting explanation does, by this margin (the RMS columns: the RMS itself; A_up: |A_up - published|, km).
SINGLE_OUT_MARGIN = {TS41: (0.25, "Table 4.1's periods"), TS44: (0.25, "Table 4.4's periods"),
                     AS42: (0.25, "Table 4.2's amplitudes"), AS44: (1.0, "Table 4.4's amplitudes"),
                     AUP: (0.01, "the upper-ribbon amplitude at 50 t")}
SHOWN = [(TS41, "T_s vs 4.1 (RMS %)", "{:.2f}"), (TS44, "T_s vs 4.4 (RMS %)", "{:.2f}"),
         (AS42, "A_s vs 4.2 (RMS km)", "{:.2f}"), (AS44, "A_s vs 4.4 (RMS %)", "{:.1f}"),
         (AUP, "A_up 50 t (km)", "{:.3f}")]


def _rms_pct(df: pd.DataFrame, quantity: str) -> float:
    """RMS of the deviation from the published values (%) of one quantity."""
    d = df[df["quantity"] == quantity]
    return float(np.sqrt(np.mean(pd.Series(deviation_pct(d["value"], d["published"]), index=d.index) ** 2)))


def printed_markdown(forensic: pd.DataFrame | None, explanations: pd.DataFrame | None = None) -> str:
    """Each hypothesis (reading of the printed equations) beside the published numbers, then the competing
    explanations.

    Parameters
    ----------
    forensic : pandas.DataFrame or None
        Columns hypothesis, quantity, case, value, published; the first hypothesis is the corrected system,
        the second the printed equations read literally.
    explanations : pandas.DataFrame or None
        :func:`sepipe.forensics.explanations.explanation_scores` (``data/report/printed_explanation_scores.csv``);
        None leaves the subsection "not computed".

    Returns
    -------
    str
    """
    if forensic is None or forensic.empty:
        return fill(T, "not_computed") + "\n\n" + explanations_markdown(explanations)
    hyps = list(dict.fromkeys(forensic["hypothesis"]))
    rows = []
    for (quantity, case), grp in forensic.groupby(["quantity", "case"], sort=False):
        vals = grp.set_index("hypothesis")["value"]
        pub_v = float(grp["published"].iloc[0])
        cells = []
        for h in hyps:
            v = float(vals.get(h, math.nan))
            cells.append(fill(T, "cell", value=v, deviation_pct=deviation(v, pub_v)) if math.isfinite(v)
                         else NOT_APPLICABLE)
        rows.append([case, quantity, fmt(pub_v)] + cells)
    literal = forensic[forensic["hypothesis"] == hyps[1]]
    corrected = forensic[forensic["hypothesis"] == hyps[0]]
    text = fill(T, "intro", rms_literal_pct=_rms_pct(literal, "T_s dominant (h)"),
                rms_corrected_pct=_rms_pct(corrected, "T_s dominant (h)"))
    return (text + "\n\n" + md_table(["case", "quantity", "published"] + hyps, rows) + "\n\n"
            + explanations_markdown(explanations))


_CHANGE = re.compile(r"^T_1 change N = (\d+) -> (\d+) %$")
_RMS_N = re.compile(r"^T_1 4\.1 RMS % N = (\d+)$")


def _n_columns(sc: pd.DataFrame, pattern: re.Pattern) -> dict[int, str]:
    """N -> column of the scores matching ``pattern`` (N: its last group), sorted by N."""
    out = {int(m.groups()[-1]): c for c in sc.columns if (m := pattern.match(str(c)))}
    return dict(sorted(out.items()))


def _n0(sc: pd.DataFrame) -> int | None:
    """The N of the runs (the ``n0`` of ``T_1 change N = n0 -> n %``), None without such columns."""
    return next((int(m.group(1)) for c in sc.columns if (m := _CHANGE.match(str(c)))), None)


def _name(label) -> str:
    """An explanation's label or family as written in the prose (italics)."""
    return f"*{label}*"


def _families(sc: pd.DataFrame) -> str:
    """The rows of ``sc`` by family, joined by "; ": a lone member by its label, several as
    ``family, f = 30, 100`` (the parameters' common ``name = `` written once)."""
    out = []
    for fam, g in sc.groupby("family", sort=False):
        if len(g) == 1:
            out.append(_name(g["explanation"].iloc[0]))
            continue
        params = [str(p) for p in g["parameter"]]
        head = params[0].split("= ")[0] + "= " if "= " in params[0] else ""
        if head and all(p.startswith(head) for p in params):
            params = params[:1] + [p[len(head):] for p in params[1:]]
        out.append(f"{_name(fam)}, {', '.join(params)}")
    return "; ".join(out)


def _span(x: pd.Series, name: str) -> dict[str, float]:
    """``{name}_lo``, ``{name}_hi``: min and max of the finite values of ``x`` (NaN if there are none)."""
    x = x[np.isfinite(x)]
    lo, hi = (float(x.min()), float(x.max())) if len(x) else (math.nan, math.nan)
    return {f"{name}_lo": lo, f"{name}_hi": hi}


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


def _table(sc: pd.DataFrame, d: dict, n0: int | None) -> str:
    """The scores side by side: the :data:`SHOWN` columns, T_1 at the largest N and its change with N."""
    rms_n = _n_columns(sc, _RMS_N)
    shown = list(SHOWN)
    if rms_n:
        shown.append((rms_n[max(rms_n)], f"T_1 vs 4.1 at N = {max(rms_n)} (RMS %)", "{:.2f}"))
    shown += [(c, f"T_1 change N = {n0} -> {n} (%)", "{:+.3f}") for n, c in _n_columns(sc, _CHANGE).items()
              if n > n0]
    rows = []
    for i, r in sc.iterrows():
        verdict = "yes" if d["fits"][i] else "no (T_s)" if not d["period_fits"][i] else "no (A_s)"
        rows.append([r["explanation"], verdict] + [fmt(r[c], spec) for c, _, spec in shown])
    return md_table(["explanation", "fits (T_s 4.1, A_s 4.2)"] + [h for _, h, _ in shown], rows)


def explanations_markdown(sc: pd.DataFrame | None) -> str:
    """Subsection "Competing explanations": the scores side by side and what they discriminate.

    Parameters
    ----------
    sc : pandas.DataFrame or None
        :func:`sepipe.forensics.explanations.explanation_scores`.

    Returns
    -------
    str
    """
    if sc is None or sc.empty or not (sc["family"] == LITERAL_FAMILY).any():
        return fill(T, "explanations.not_computed")
    sc = sc.reset_index(drop=True)
    d = discrimination(sc)
    lit, fits, n0 = d["literal"], d["fits"], _n0(sc)
    fit, ref = sc[fits], sc[sc["family"] == REFERENCE_FAMILY]
    no_period, no_amp = sc[~d["period_fits"]], sc[d["period_fits"] & ~fits]
    best = sc.loc[sc[TS41].idxmin()] if sc[TS41].notna().any() else pd.Series({"explanation": NOT_APPLICABLE,
                                                                               TS41: math.nan})
    parts = [fill(T, "explanations.intro", n_total=len(sc), match_pp=MATCH_PERIOD_PP, match_km=MATCH_AMPLITUDE_KM,
                  upper_published=published.UPPER_AMPLITUDE_50T_KM), _table(sc, d, n0)]
    parts.append(fill(T, "explanations.periods", n_fit=int(d["period_fits"].sum()), n_total=len(sc),
                      literal_ts=lit[TS41], literal_cw=lit[TS44], match_pp=MATCH_PERIOD_PP,
                      best=_name(best["explanation"]), best_ts=best[TS41],
                      missing=_families(no_period) or NOT_APPLICABLE,
                      **_span(sc.loc[d["period_fits"], TS41], "ts"), **_span(sc.loc[d["period_fits"], TS44], "cw"),
                      **_span(no_period[TS41], "missing_ts")))
    amp = dict(literal_a42=lit[AS42], literal_a44=lit[AS44], **_span(fit[AS42], "a42"), **_span(fit[AS44], "a44"))
    if len(no_amp):
        parts.append(fill(T, "explanations.amplitudes.excluded", excluded=_families(no_amp),
                          **_span(no_amp[AS42], "excluded_a42"), **amp))
    else:
        parts.append(fill(T, "explanations.amplitudes.none_excluded", **amp))
    c, pub_up = d["closest_upper"], published.UPPER_AMPLITUDE_50T_KM
    closest = NOT_APPLICABLE if c is None else _name(c["explanation"])
    singled_up = SINGLE_OUT_MARGIN[AUP][1] in d["singled_out"]
    direction = fill(T, "direction.stiffer" if lit[AUP] > pub_up else "direction.softer")
    parts.append(fill(T, "explanations.upper.literal" if singled_up else "explanations.upper.other",
                      published=pub_up, literal=lit[AUP], literal_ratio=lit[AUP] / pub_up, closest=closest,
                      closest_value=math.nan if c is None else c[AUP], direction=direction,
                      **_span(fit[AUP], "up")))
    later = sorted(n for n in d["n_change"] if n0 is not None and n > n0)
    if later:
        n_next, n_last = later[0], later[-1]
        nx, nl = d["n_change"][n_next], d["n_change"][n_last]
        parts.append(fill(T, "explanations.n.distinct" if d["n_distinct"] else "explanations.n.same",
                          n0=n0, n_next=n_next, n_last=n_last, next_lo=nx[0], next_hi=nx[1], next_literal=nx[2],
                          last_lo=nl[0], last_hi=nl[1], last_literal=nl[2], spread_pp=N_DISTINCT_PP))
    o = d["closest_other_upper"]
    lit_closest = c is not None and (c.name == lit.name or c[AUP] == lit[AUP])  # the literal index, or a tie
    shown_c = o if lit_closest else c
    upper_phrase = fill(T, "upper_phrase.tied" if lit_closest else "upper_phrase.other",
                        closest=NOT_APPLICABLE if shown_c is None else _name(shown_c["explanation"]),
                        closest_value=math.nan if shown_c is None else shown_c[AUP], literal_up=lit[AUP])
    concl = dict(n_fit=int(fits.sum()), n_total=len(sc), published_up=pub_up, upper_phrase=upper_phrase,
                 ref_ts=float(ref[TS41].iloc[0]) if len(ref) else math.nan,
                 excluded=_families(sc[~fits & (sc["family"] != REFERENCE_FAMILY)]) or NOT_APPLICABLE,
                 **_span(fit[TS41], "ts"))
    block = "explanations.conclusion.singled" if d["singled_out"] else "explanations.conclusion.none"
    names = d["singled_out"]
    singled = ", ".join(names[:-1]) + (" and " if len(names) > 1 else "") + (names[-1] if names else "")
    parts.append(fill(T, block, singled=singled, **concl))
    return "\n\n".join(parts)
