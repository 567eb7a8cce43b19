"""Competing explanations of the published periods (:mod:`sepipe.forensics.explanations`).

The literal printed index must be the same model in the energy-derived code and in the transcription of the
printed equations; the stiff-upper constructions must tend to the rigid upper ribbon; and on the published
cases the scores must say what the report says: the periods and amplitudes fit every stiff-upper explanation
alike, and none of the published numbers singles out the literal index. A subset of the explanations keeps
this module at about 30 s; the tolerances come from the full run (``data/report/printed_explanation_scores.csv``,
thesis preset, N = 5, 24 h from rest), quoted beside each assertion.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from sepipe import forensics
from sepipe.analysis import published
from sepipe.forensics.explanations import (LITERAL_FAMILY, Explanation, default_explanations, explanation_scores,
                                           explanation_table, first_period_h, rigid_upper, stiffen_upper)
from sepipe.physics.discretization import assumed_modes
from sepipe.physics.params import KM, TONNE
from sepipe.physics.longitudinal.statics import solve_equilibrium
from sepipe.analysis.printed_verdicts import discrimination
from sepipe.rendering.report.printed import explanations_markdown


@pytest.fixture(scope="module")
def p50():
    return forensics.thesis_params().with_(m_s=50 * TONNE)


def test_literal_index_equals_printed_transcription(p50):
    # independent implementations: the energies with upper_first = N + 1 and the printed matrices with the
    # literal j (measured: 4e-15 relative)
    lit = next(e for e in default_explanations() if e.family == LITERAL_FAMILY)
    for n in (3, 5):
        T = first_period_h(lit.model(p50, n))
        assert T == pytest.approx(forensics.linear_period_printed(p50, n, {forensics.LIT}), rel=1e-9)
    # at N = 5 the literal index is the fixed start k = 6; at N = 7 they differ (the literal index moves)
    k6 = Explanation("k6", "upper basis from k", "k = 6", upper_first=6)
    assert first_period_h(k6.model(p50, 5)) == pytest.approx(first_period_h(lit.model(p50, 5)), rel=1e-12)
    assert abs(first_period_h(k6.model(p50, 7)) / first_period_h(lit.model(p50, 7)) - 1) > 1e-4


def test_stiffen_upper_scales_the_upper_block_only(p50):
    m = assumed_modes.build(p50, 5)
    n = 5
    keep, eps0 = stiffen_upper(m, 10.0), stiffen_upper(m, 10.0, design_tension=False)
    assert np.allclose(keep.K[:n, :n], m.K[:n, :n], rtol=1e-14, atol=0)
    assert np.allclose(keep.K[n:, n:], 10.0 * m.K[n:, n:], rtol=1e-13, atol=0)
    assert np.array_equal(keep.g_el, m.g_el)  # design tension: the pre-tension force is unchanged
    assert np.allclose(eps0.g_el[n:], 10.0 * m.g_el[n:], rtol=1e-13, atol=0)  # eps0 kept: it scales with EA
    assert np.allclose(eps0.g_el[:n], m.g_el[:n], rtol=1e-14, atol=0)
    other = stiffen_upper(m, 1.0)
    other.method = "fem"  # samples not known to split into lower, then upper: refused
    with pytest.raises(ValueError, match="assumed-modes"):
        stiffen_upper(other, 2.0)


def test_ea_to_infinity_and_k_to_infinity_tend_to_the_rigid_upper_ribbon(p50):
    m = assumed_modes.build(p50, 5)
    rigid = rigid_upper(m)
    T_rigid = first_period_h(rigid)
    assert rigid.n == 5 and not np.any(rigid.probes["upper"])
    # EA x f at design tension: T_1 / T_rigid - 1 = 0.194 / f (measured at f = 1e3, 1e4, 1e6, 1e8)
    for f in (1e3, 1e6):
        assert first_period_h(stiffen_upper(m, f)) / T_rigid - 1 == pytest.approx(0.194 / f, rel=0.01)
    # and the same static state: the station at -3.1909 km, the upper ribbon's end within 3 mm of its reference
    s = stiffen_upper(m, 1e6)
    q, qr = solve_equilibrium(s).q, solve_equilibrium(rigid).q
    assert s.probes["station"] @ q == pytest.approx(rigid.probes["station"] @ qr, abs=1.0)  # m
    assert abs(s.probes["upper"] @ q) / KM < 3e-6
    # eps0 kept: the period tends to within 0.03 % of the rigid one (a different reference tension)
    assert first_period_h(stiffen_upper(m, 1e6, design_tension=False)) / T_rigid - 1 == pytest.approx(3.0e-4,
                                                                                                        abs=2e-5)
    # upper basis from k: ~0.064 / k^2 (k = 11: 5.3e-4, k = 40: 4.5e-5), decreasing to the rigid limit
    d = [first_period_h(assumed_modes.build(p50, 5, upper_first=k)) / T_rigid - 1 for k in (6, 11, 40)]
    assert d[0] > d[1] > d[2] > 0 and d[2] < 5e-5


SUBSET = ("lowest basis j = 1..N (the derivation)", "printed index j = N+1..2N", "upper basis from j = 3",
          "upper basis from j = 11", "upper EA x 100, design tension", "upper EA x 100, eps0 kept",
          "rigid upper ribbon", "Legendre basis, printed index")


@pytest.fixture(scope="module")
def scores():
    chosen = [e for e in default_explanations() if e.label in SUBSET]
    assert len(chosen) == len(SUBSET)
    table = explanation_table(chosen, n_values=(5, 6, 10))
    assert list(table.columns) == ["explanation", "family", "parameter", "n_modes", "quantity", "case",
                                   "published", "value"]
    return explanation_scores(table).set_index("explanation", drop=False)


def test_scores_periods_fit_every_stiff_upper_explanation(scores):
    ts = scores["T_s 4.1 RMS %"]
    lit = ts["printed index j = N+1..2N"]
    assert lit == pytest.approx(0.769, abs=0.02)  # measured 0.769 %
    # within 0.25 pp of the literal index (measured: k = 3 0.954, k = 11 0.752, EA x 100 0.781, rigid 0.745,
    # EA x 100 with eps0 kept 0.820 %)
    for label in SUBSET[2:7]:
        assert ts[label] <= lit + 0.25, label
    assert ts["rigid upper ribbon"] < lit  # the best fit of Table 4.1 is not the literal index
    assert ts["lowest basis j = 1..N (the derivation)"] > 30  # 35.6 %
    assert ts["Legendre basis, printed index"] > lit + 0.9  # 1.90 %
    # Table 4.4 periods: 0.20-0.49 % for all that fit Table 4.1 (literal 0.386 %)
    assert scores.loc[list(SUBSET[1:7]), "T_s 4.4 RMS %"].max() < 0.6


def test_scores_amplitudes_exclude_only_the_eps0_kept_scaling(scores):
    a42 = scores["A_s 4.2 RMS km"]
    lit = a42["printed index j = N+1..2N"]
    assert lit == pytest.approx(0.989, abs=0.02)  # the +1 km static offset of the printed constants
    for label in ("upper basis from j = 3", "upper basis from j = 11", "upper EA x 100, design tension",
                  "rigid upper ribbon"):
        assert abs(a42[label] - lit) < 0.05, label  # measured 0.95-1.00 km
    assert a42["upper EA x 100, eps0 kept"] > 1000  # 1895 km: f times the design tension at q = 0


def test_scores_upper_amplitude_and_n_dependence_do_not_single_out_the_literal_index(scores):
    up = scores["A_up 50 t km"]
    pub = published.UPPER_AMPLITUDE_50T_KM
    assert up["printed index j = N+1..2N"] == pytest.approx(0.289, abs=0.01)  # 3.9 x the published 0.075
    assert abs(up["upper EA x 100, design tension"] - pub) < 0.01  # 0.072 km
    assert up["rigid upper ribbon"] == 0.0 and up["Legendre basis, printed index"] == 0.0
    # change of T_1 (50 t) with N: literal +0.019 / +0.930 %, rigid +0.029 / +0.993 % (N = 5 -> 6 / 10)
    for col in ("T_1 change N = 5 -> 6 %", "T_1 change N = 5 -> 10 %"):
        lit = scores.loc["printed index j = N+1..2N", col]
        assert abs(scores.loc["rigid upper ribbon", col] - lit) < 0.1, col
    d = discrimination(scores.reset_index(drop=True))
    assert d["singled_out"] == []
    assert d["closest_upper"]["explanation"] == "upper EA x 100, design tension"
    assert not d["fits"][SUBSET.index("upper EA x 100, eps0 kept")]


def test_report_subsection_renders(scores):
    text = explanations_markdown(scores.reset_index(drop=True))
    assert text.startswith("### Competing explanations")
    assert "no published number singles out the literal index" in text
    assert "nan" not in text.lower().split() and "{" not in text
    assert "Not computed" in explanations_markdown(None)
    assert math.isfinite(scores["T_1 4.1 RMS % N = 10"].max())


def test_report_wording_follows_the_data(scores):
    # the blocks are chosen from the numbers: a literal index matching the 0.075 km upper amplitude, or
    # drifting with N unlike the others, would be reported as singling it out
    sc = scores.reset_index(drop=True).copy()
    lit = sc.index[sc["family"] == LITERAL_FAMILY][0]
    ea100 = sc.index[sc["explanation"] == "upper EA x 100, design tension"][0]
    sc.loc[lit, "A_up 50 t km"] = published.UPPER_AMPLITUDE_50T_KM
    sc.loc[lit, "T_1 change N = 5 -> 10 %"] += 1.0
    # still not singled out while E A x 100 misses 0.075 km by 0.003 km, within the 0.01 km margin
    assert discrimination(sc)["singled_out"] == ["the change with N"]
    sc.loc[ea100, "A_up 50 t km"] = 0.2
    assert discrimination(sc)["singled_out"] == ["the upper-ribbon amplitude at 50 t", "the change with N"]
    text = explanations_markdown(sc)
    assert "only the upper-ribbon amplitude at 50 t and the change with N single out the literal index" in text
    assert "the literal index is the closest" in text and "{" not in text


def test_coinciding_explanations_are_run_once(monkeypatch):
    """At N = 5 the printed index is the upper basis from k = 6: one run per published case serves both rows
    (the same numbers, not recomputed); at N = 7 they differ and both T_1 are computed."""
    from sepipe.forensics import explanations as ex

    calls, periods = [], []
    real_run, real_period = ex.run_case, ex.first_period_h
    monkeypatch.setattr(ex, "run_case", lambda model, *a: calls.append(model.n) or real_run(model, *a))
    monkeypatch.setattr(ex, "first_period_h", lambda model: periods.append(model.n) or real_period(model))
    chosen = [e for e in default_explanations() if e.label in ("printed index j = N+1..2N", "upper basis from j = 6")]
    table = explanation_table(chosen, n_values=(5, 7), duration_h=2.0, output_step_min=10.0)
    cases = len(published.TABLE_4_1_PERIOD_H) + len(published.COUNTERWEIGHT_ROWS)
    assert len(calls) == cases  # not 2 x cases
    # T_1 inside each run, and at N = 7 two different models per Table 4.1 case
    assert len(periods) == cases + 2 * len(published.TABLE_4_1_PERIOD_H)
    at5 = table[table["n_modes"] == 5].pivot_table(index=["quantity", "case"], columns="explanation", values="value")
    np.testing.assert_array_equal(at5["printed index j = N+1..2N"], at5["upper basis from j = 6"])
