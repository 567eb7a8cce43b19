"""The markdown report of the printed-equations forensics: the tables of docs/printed_equations.md.

:func:`report` measures every hypothesis (:mod:`sepipe.forensics.hypotheses`) and writes the score, period
and amplitude tables, the climber and static-offset tables and, optionally, the exhaustive subset search.
``python -m sepipe.forensics`` prints it.
"""
from __future__ import annotations

import time

from ..analysis import published
from ..physics.params import TONNE
from ..rendering.markdown import fmt, md_table
from .dynamics import station_equilibrium_km
from .hypotheses import (CLIMBER_100, LIT, Hypothesis, _published, _run_case, best_time_scale, default_hypotheses,
                         measure, offset_fit, subset_search, thesis_params)
from .switches import TYPOS


def _f(x, spec="{:.2f}") -> str:
    """A number of the report's cells (``—`` for None or NaN): :func:`sepipe.rendering.markdown.fmt`."""
    return fmt(x, spec)


def report(hypotheses: list[Hypothesis] | None = None, search: bool = True) -> str:
    """Measure the hypotheses and return the markdown tables of docs/printed_equations.md."""
    t0 = time.time()
    base = thesis_params()
    hyps = default_hypotheses() if hypotheses is None else hypotheses
    res = [measure(h, base) for h in hyps]
    by_label = {r["hypothesis"].label: r for r in res}
    f = frozenset

    # derived rows: a pure time-unit error of the corrected model; literal j + one fitted offset
    ref = by_label.get("corrected (= sepipe.physics.discretization.model)")
    if ref is not None:
        c = best_time_scale(ref)
        res.append(measure(Hypothesis(f"corrected, time axis x {c:.3f} (fitted)", "fit", time_scale=c), base))
    if LIT in by_label:
        h_lit = by_label[LIT]["hypothesis"]
        dm = offset_fit(by_label[LIT], base, h_lit)
        res.append(measure(Hypothesis(f"literal j + m_c {dm / TONNE:+.2f} t (fitted)", "fit", f({LIT}), dm_c=dm),
                           base))
        h_cl = Hypothesis("literal j, climber 100 kg", "fit", f({LIT}), changes=CLIMBER_100)
        m_cl = by_label.get(h_cl.label) or measure(h_cl, base)
        dm2 = offset_fit(m_cl, base, h_cl)
        res.append(measure(Hypothesis(f"literal j, climber 100 kg, m_c {dm2 / TONNE:+.2f} t (fitted)", "fit",
                                      f({LIT}), changes=CLIMBER_100, dm_c=dm2), base))

    Tp, Ap, _, _ = _published()
    cw = published.COUNTERWEIGHT_ROWS
    out = ["### Scores (deviation from the published numbers; smaller is better)\n", md_table(
        ["hypothesis", "group", "status", "T_s 4.1 RMS % (dominant)", "T_s 4.1 RMS % (crossings)",
         "T_1 linear RMS %", "A_s 4.2 RMS km", "T_s 4.4 cw RMS %", "A_s 4.4 cw RMS %"],
        [[r["hypothesis"].label, r["hypothesis"].group, r["status"], _f(r["dT"], "{:.1f}"), _f(r["dTc"], "{:.1f}"),
          _f(r["dT1"], "{:.1f}"), _f(r["dA"]), _f(r["dT_cw"], "{:.1f}"), _f(r["dA_cw"], "{:.1f}")] for r in res])]
    ms_hdr = [f"{m:g} t" for m in published.STATION_MASS_T]
    cw_hdr = [f"m_c {m:g}" for m in cw]
    out.append("\n### T_s (h): dominant period of the station displacement, 24 h from rest, m_c = 330 t; "
               "Table 4.4 counterweight rows at m_s = 200 t\n")
    rows = [["**published**"] + [_f(x) for x in Tp] + [_f(v[0]) for v in cw.values()]]
    rows += [[r["hypothesis"].label] + [_f(x) for x in r["T"]] + [_f(x) for x in r["cw_T"]] for r in res]
    out.append(md_table(["hypothesis"] + ms_hdr + cw_hdr, rows))
    out.append("\n### T_s (h) from mean-level crossings, and first linear period T_1 (h) about the static solution\n")
    rows = [["**published**"] + [_f(x) for x in Tp] + [_f(x) for x in Tp]]
    rows += [[r["hypothesis"].label] + [_f(x) for x in r["Tc"]] + [_f(x) for x in r["T1"]] for r in res]
    out.append(md_table(["hypothesis"] + [f"cross. {h}" for h in ms_hdr] + [f"T_1 {h}" for h in ms_hdr], rows))
    out.append("\n### A_s (km, half peak-to-peak of the station displacement); A_c and upper-ribbon amplitude "
               "at 50 t; Table 4.4 counterweight rows at m_s = 200 t\n")
    Acp = list(published.TABLE_4_4_CW_AMPLITUDE_KM.values())
    rows = [["**published**"] + [_f(x) for x in Ap] + [_f(Acp[0]), _f(published.UPPER_AMPLITUDE_50T_KM, "{:.3f}")]
            + [_f(v[1], "{:.1f}") for v in cw.values()]]
    rows += [[r["hypothesis"].label] + [_f(x) for x in r["A"]] + [_f(r["Ac"][0]), _f(r["Aup50"], "{:.3f}")]
             + [_f(x, "{:.1f}") for x in r["cw_A"]] for r in res]
    out.append(md_table(["hypothesis"] + ms_hdr + ["A_c 50 t", "A_up 50 t"] + cw_hdr, rows))

    out.append("\n### Table 4.3: A_s (km) vs climber mass at d_e = 20000 km, m_s = 200 t\n")
    rows = [["**published**"] + [_f(v) for v in published.TABLE_4_3_AMPLITUDE_KM.values()] + ["+0.70 / +0.80"]]
    for lbl, sw in (("corrected", f()), ("De_over_R", f({"De_over_R"})), ("literal j", f({LIT})),
                    ("literal j + De_over_R", f({LIT, "De_over_R"}))):
        h = Hypothesis(lbl, "climber", sw)
        A = [_run_case(h, base.with_(m_s=200 * TONNE, m_e=me, d_e=20000e3))["A"]
             for me in published.TABLE_4_3_AMPLITUDE_KM]
        rows.append([lbl] + [_f(a) for a in A] + [f"{A[1] - A[0]:+.2f} / {A[2] - A[1]:+.2f}"])
    out.append(md_table(["hypothesis", "100 kg", "500 kg", "1000 kg", "increments 100→500 / 500→1000"], rows))

    out.append("\n### Static station offset u_1H (km) of the literal-j equations vs constants the thesis does "
               "not print\n")
    sens = [("thesis preset", {}), ("g = mu/R^2", dict(g=base.mu / base.R**2)), ("g = 9.80665", dict(g=9.80665)),
            ("R = 6378.137 km", dict(R=6378137.0)), ("R = 6371 km", dict(R=6371e3)),
            ("R_G = 42190 km", dict(R_G=42190e3)), ("R_G = 42206.6 km (= R + 1.035 L01)", dict(R_G=42206.6e3)),
            ("m_c = 330.34 t", dict(m_c=330.34e3)), ("climber 100 kg", dict(CLIMBER_100))]
    rows = [[lbl] + [_f(station_equilibrium_km(base.with_(m_s=ms * TONNE, **ch), 5, {LIT}))
                     for ms in (50.0, 200.0, 500.0)] for lbl, ch in sens]
    rows.append(["**published A_s**", "2.20", "2.65", "3.85"])
    out.append(md_table(["constants", "50 t", "200 t", "500 t"], rows))

    if search:
        out.append("\n### Exhaustive search over all admissible subsets of the typo switches (linearized; score = "
                   "RMS % T_1 vs 4.1 + RMS % A_s vs 4.2 + RMS % A_s vs 4.4 cw rows)\n")
        best, best_nolit, n_sub = subset_search(base)
        rows = [[k + 1, "+".join(sorted(b["switches"])) or "(none)", _f(b["score"], "{:.1f}"),
                 _f(b["dT1"], "{:.1f}"), _f(b["dA"], "{:.1f}"), _f(b["dA_cw"], "{:.1f}"), _f(b["Aup50"], "{:.3f}")]
                for k, b in enumerate(best)]
        if best_nolit is not None:
            b = best_nolit
            rows.append(["best without *_literal", "+".join(sorted(b["switches"])) or "(none)",
                         _f(b["score"], "{:.1f}"), _f(b["dT1"], "{:.1f}"), _f(b["dA"], "{:.1f}"),
                         _f(b["dA_cw"], "{:.1f}"), _f(b["Aup50"], "{:.3f}")])
        out.append(f"{n_sub} subsets of {len(set(TYPOS) - {'De_over_R'})} switches (De_over_R left out: no climber); "
                   "subsets that flutter, are unstable or have no equilibrium are dropped.\n")
        out.append(md_table(["rank", "switches", "score", "T_1 RMS %", "A_s 4.2 RMS %", "A_s cw RMS %",
                           "A_up 50 t (km)"], rows))
    out.append(f"\n_Generated by `python -m sepipe.forensics` in {time.time() - t0:.0f} s (thesis preset, N = 5 "
               "unless stated, DOP853 rtol 1e-9, atol 1e-4 m, 24 h from rest, 2-min output)._")
    return "\n".join(out)
