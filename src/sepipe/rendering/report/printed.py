"""Report section "Where the published numbers come from: the printed equations": which reading of the
thesis' section 3.3 gives the published numbers (rule ``compute_printed_variant``), and which of the competing
stiff-upper-ribbon explanations the published numbers tell apart (:mod:`sepipe.forensics.explanations`).
The verdicts are the records of :mod:`sepipe.analysis.printed_verdicts`; this module words them with
``templates/printed.md``."""
from __future__ import annotations

import pandas as pd

from ...analysis import printed_verdicts as pv
from ..markdown import NOT_APPLICABLE, fmt, md_table
from .prose import fill

__all__ = ["explanations_markdown", "printed_markdown"]

T = "printed"
# header and format of each score column of the table (pv.TABLE_COLUMNS, in order)
SHOWN = {pv.TS41: ("T_s vs 4.1 (RMS %)", "{:.2f}"), pv.TS44: ("T_s vs 4.4 (RMS %)", "{:.2f}"),
         pv.AS42: ("A_s vs 4.2 (RMS km)", "{:.2f}"), pv.AS44: ("A_s vs 4.4 (RMS %)", "{:.1f}"),
         pv.AUP: ("A_up 50 t (km)", "{:.3f}")}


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
    rec = pv.comparison(forensic)
    if rec is None:
        return fill(T, "not_computed") + "\n\n" + explanations_markdown(explanations)
    rows = [[case, quantity, fmt(pub)] + [NOT_APPLICABLE if c is None else fill(T, "cell", value=c[0],
                                                                                 deviation_pct=c[1])
                                          for c in cells] for case, quantity, pub, cells in rec.rows]
    text = fill(T, "intro", rms_literal_pct=rec.rms_literal_pct, rms_corrected_pct=rec.rms_corrected_pct)
    return (text + "\n\n" + md_table(["case", "quantity", "published", *rec.hypotheses], rows) + "\n\n"
            + explanations_markdown(explanations))


def _name(label) -> str:
    """An explanation's label or family as written in the prose (italics)."""
    return f"*{label}*"


def _families(members: tuple) -> str:
    """The ``(family, explanation, parameter)`` members by family (in order of first appearance), joined by
    "; ": a lone member by its label, several as ``family, f = 30, 100`` (the parameters' common ``name = ``
    written once)."""
    groups: dict[str, list] = {}
    for fam, label, param in members:
        groups.setdefault(fam, []).append((label, param))
    out = []
    for fam, g in groups.items():
        if len(g) == 1:
            out.append(_name(g[0][0]))
            continue
        params = [p for _, p in g]
        head = params[0].split("= ")[0] + "= " if "= " in params[0] else ""
        if head and all(p.startswith(head) for p in params):
            params = params[:1] + [p[len(head):] for p in params[1:]]
        out.append(f"{_name(fam)}, {', '.join(params)}")
    return "; ".join(out)


def _span(v: pv.Explanations, key: str, name: str | None = None) -> dict[str, float]:
    """The span ``key`` of the record as the template fields ``{name}_lo``, ``{name}_hi``."""
    name = key if name is None else name
    return {f"{name}_lo": v.spans[f"{key}_lo"], f"{name}_hi": v.spans[f"{key}_hi"]}


def _table(v: pv.Explanations) -> str:
    """The scores side by side: the :data:`SHOWN` columns, T_1 at the largest N and its change with N."""
    heads = [SHOWN[c][0] for c in pv.TABLE_COLUMNS]
    specs = [SHOWN[c][1] for c in pv.TABLE_COLUMNS]
    if v.rms_n_max is not None:
        heads.append(f"T_1 vs 4.1 at N = {v.rms_n_max} (RMS %)")
        specs.append("{:.2f}")
    heads += [f"T_1 change N = {v.n0} -> {n} (%)" for n in v.later]
    specs += ["{:+.3f}"] * len(v.later)
    rows = [[label, "yes" if fits else "no (T_s)" if not period_fits else "no (A_s)"]
            + [fmt(x, spec) for x, spec in zip(values, specs)] for label, period_fits, fits, values in v.rows]
    return md_table(["explanation", "fits (T_s 4.1, A_s 4.2)", *heads], rows)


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
    v = pv.explanations(sc)
    if v is None:
        return fill(T, "explanations.not_computed")
    lit = v.literal
    parts = [fill(T, "explanations.intro", n_total=v.n_total, match_pp=pv.MATCH_PERIOD_PP,
                  match_km=pv.MATCH_AMPLITUDE_KM, upper_published=v.published_up), _table(v)]
    parts.append(fill(T, "explanations.periods", n_fit=v.n_fit_periods, n_total=v.n_total, literal_ts=lit[pv.TS41],
                      literal_cw=lit[pv.TS44], match_pp=pv.MATCH_PERIOD_PP,
                      best=_name(NOT_APPLICABLE if v.best is None else v.best), best_ts=v.best_ts,
                      missing=_families(v.missing) or NOT_APPLICABLE, **_span(v, "period_ts", "ts"),
                      **_span(v, "period_cw", "cw"), **_span(v, "missing_ts")))
    amp = dict(literal_a42=lit[pv.AS42], literal_a44=lit[pv.AS44], **_span(v, "a42"), **_span(v, "a44"))
    if v.amplitudes_excluded:
        parts.append(fill(T, "explanations.amplitudes.excluded", excluded=_families(v.amplitudes_excluded),
                          **_span(v, "excluded_a42"), **amp))
    else:
        parts.append(fill(T, "explanations.amplitudes.none_excluded", **amp))
    pub_up = v.published_up
    parts.append(fill(T, "explanations.upper.literal" if v.upper_singled else "explanations.upper.other",
                      published=pub_up, literal=lit[pv.AUP], literal_ratio=lit[pv.AUP] / pub_up,
                      closest=NOT_APPLICABLE if v.closest is None else _name(v.closest),
                      closest_value=v.closest_value,
                      direction=fill(T, "direction.stiffer" if v.stiffer else "direction.softer"),
                      **_span(v, "up")))
    if v.later:
        n_next, n_last = v.later[0], v.later[-1]
        nx, nl = v.n_change[n_next], v.n_change[n_last]
        parts.append(fill(T, "explanations.n.distinct" if v.n_distinct else "explanations.n.same",
                          n0=v.n0, n_next=n_next, n_last=n_last, next_lo=nx[0], next_hi=nx[1], next_literal=nx[2],
                          last_lo=nl[0], last_hi=nl[1], last_literal=nl[2], spread_pp=pv.N_DISTINCT_PP))
    upper_phrase = fill(T, "upper_phrase.tied" if v.literal_closest else "upper_phrase.other",
                        closest=NOT_APPLICABLE if v.shown is None else _name(v.shown),
                        closest_value=v.shown_value, literal_up=lit[pv.AUP])
    names = v.singled_out
    singled = ", ".join(names[:-1]) + (" and " if len(names) > 1 else "") + (names[-1] if names else "")
    parts.append(fill(T, "explanations.conclusion.singled" if names else "explanations.conclusion.none",
                      singled=singled, n_fit=v.n_fit, n_total=v.n_total, published_up=pub_up,
                      upper_phrase=upper_phrase, ref_ts=v.ref_ts, excluded=_families(v.excluded) or NOT_APPLICABLE,
                      **_span(v, "ts")))
    return "\n\n".join(parts)
