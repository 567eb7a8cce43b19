"""The printed-equations section's verdicts (sepipe.analysis.printed_verdicts) by value, on small hand-made
score and forensic tables whose answers are worked out by hand beside each assertion; and the rendering of
the same records leaves no field unfilled."""
from __future__ import annotations

import math

import pandas as pd
import pytest

from sepipe.analysis import printed_verdicts as pv
from sepipe.analysis.published import UPPER_AMPLITUDE_50T_KM as PUB
from sepipe.rendering.report.printed import explanations_markdown, printed_markdown

COLS = ["explanation", "family", "parameter", pv.TS41, pv.TS44, pv.AS42, pv.AS44, pv.AUP,
        "T_1 4.1 RMS % N = 3", "T_1 4.1 RMS % N = 10", "T_1 change N = 5 -> 3 %", "T_1 change N = 5 -> 6 %",
        "T_1 change N = 5 -> 10 %"]


def _scores() -> pd.DataFrame:
    rows = [("derived", "reference", "k = 1", 35.0, 17.0, 1.3, 48.0, 4.8, 15.0, 18.0, -1.3, 0.08, 0.90),
            ("literal", "printed index", "k = N + 1", 0.77, 0.39, 0.99, 2.3, 0.289, 1.4, 1.4, -1.4, 0.02, 0.93),
            ("k = 3", "upper basis from k", "k = 3", 0.90, 0.40, 1.00, 2.4, 0.200, 1.5, 1.5, -1.4, 0.03, 0.95),
            ("k = 11", "upper basis from k", "k = 11", 0.80, 0.41, 0.98, 2.2, 0.300, 1.5, 1.5, -1.4, 0.02, 0.99),
            ("EA x 100", "upper EA", "f = 100", 0.70, 0.38, 1.10, 2.5, PUB + 0.003, 1.4, 1.4, -1.4, 0.03, 1.00),
            ("EA kept", "upper EA eps0", "f = 100", 0.75, 0.40, 1895.0, 99.0, 30.0, 1.4, 1.4, -1.4, 0.03, 0.95),
            ("soft", "soft", "-", 5.0, 3.0, 1.0, 2.0, 1.0, 5.0, 5.0, -1.0, 0.2, 2.0)]
    return pd.DataFrame(rows, columns=COLS)


def test_discrimination_criteria():
    d = pv.discrimination(_scores())
    # T_s 4.1 within 0.77 + 0.25 = 1.02 %: literal, k = 3, k = 11, EA x 100, EA kept; A_s 4.2 within 1.24 km
    assert list(d["period_fits"]) == [False, True, True, True, True, True, False]
    assert list(d["fits"]) == [False, True, True, True, True, False, False]
    assert d["closest_upper"]["explanation"] == "EA x 100" == d["closest_other_upper"]["explanation"]
    assert d["n_change"][10] == (0.93, 1.00, 0.93) and d["n_change"][3] == (-1.4, -1.4, -1.4)
    assert not d["n_distinct"]  # the literal's 0.93 % is 0.02 pp from k = 3's 0.95 % at N = 10
    # no published number singled out: k = 11 beats the literal on 4.1 (0.80 < 0.77 + 0.25) and so on
    assert d["singled_out"] == []


def test_explanations_record():
    v = pv.explanations(_scores())
    assert (v.n_total, v.n_fit_periods, v.n_fit) == (7, 5, 4)
    assert v.literal == {pv.TS41: 0.77, pv.TS44: 0.39, pv.AS42: 0.99, pv.AS44: 2.3, pv.AUP: 0.289}
    assert (v.best, v.best_ts) == ("EA x 100", 0.70)
    assert v.missing == (("reference", "derived", "k = 1"), ("soft", "soft", "-"))
    assert v.amplitudes_excluded == (("upper EA eps0", "EA kept", "f = 100"),)
    assert [m[1] for m in v.excluded] == ["EA kept", "soft"]  # the reference left out
    assert (v.spans["period_ts_lo"], v.spans["period_ts_hi"]) == (0.70, 0.90)
    assert (v.spans["ts_lo"], v.spans["ts_hi"]) == (0.70, 0.90)
    assert (v.spans["up_lo"], v.spans["up_hi"]) == (pytest.approx(PUB + 0.003), 0.300)  # EA x 100 .. k = 11
    assert (v.spans["missing_ts_lo"], v.spans["missing_ts_hi"]) == (5.0, 35.0)
    assert (v.spans["excluded_a42_lo"], v.spans["excluded_a42_hi"]) == (1895.0, 1895.0)
    assert v.closest == "EA x 100" and v.closest_value == pytest.approx(PUB + 0.003)
    assert v.stiffer and not v.upper_singled and not v.literal_closest and v.shown == "EA x 100"
    assert (v.n0, v.later, v.rms_n_max, v.ref_ts) == (5, (6, 10), 10, 35.0)
    assert v.singled_out == () and not v.n_distinct
    assert v.rows[1][:3] == ("literal", True, True) and v.rows[5][:3] == ("EA kept", True, False)
    assert v.rows[1][3] == (0.77, 0.39, 0.99, 2.3, 0.289, 1.4, 0.02, 0.93)  # scores, RMS at N = 10, changes
    assert pv.explanations(None) is None and pv.explanations(_scores().iloc[[0, 2]]) is None


def test_the_verdicts_follow_the_data():
    sc = _scores()
    sc.loc[1, pv.AUP] = PUB  # the literal index hits the upper amplitude; EA x 100 misses it by 0.003 km
    v = pv.explanations(sc)
    assert v.literal_closest and v.shown == "EA x 100" and not v.upper_singled  # within the 0.01 km margin
    sc.loc[4, pv.AUP] = 0.2
    sc.loc[1, "T_1 change N = 5 -> 10 %"] = 2.0  # 1 pp from every other fitting explanation
    v = pv.explanations(sc)
    assert v.upper_singled and v.n_distinct and not v.stiffer and v.closest == "literal"
    assert v.singled_out == ("the upper-ribbon amplitude at 50 t", "the change with N")
    text = explanations_markdown(sc)
    assert "{" not in text and "}" not in text and "nan" not in text.lower().split()


def _forensic() -> pd.DataFrame:
    rows = []
    for hyp, vals in (("corrected", (2.0, 3.0)), ("literal", (4.4, math.nan))):
        rows += [dict(hypothesis=hyp, quantity="T_s dominant (h)", case="m_s = 50 t", published=4.0, value=vals[0]),
                 dict(hypothesis=hyp, quantity="A_s (km)", case="m_s = 50 t", published=2.0, value=vals[1])]
    rows.append(dict(hypothesis="corrected", quantity="T_s dominant (h)", case="m_s = 100 t", published=5.0,
                     value=5.0))
    return pd.DataFrame(rows)


def test_comparison_record():
    c = pv.comparison(_forensic())
    assert c.hypotheses == ("corrected", "literal")
    assert c.rms_literal_pct == pytest.approx(10.0)  # one period, 4.4 against 4.0
    assert c.rms_corrected_pct == pytest.approx(math.sqrt((50.0 ** 2 + 0.0) / 2))  # -50 % and 0 %
    assert c.rows[0] == ("m_s = 50 t", "T_s dominant (h)", 4.0, ((2.0, -50.0), (4.4, pytest.approx(10.0))))
    assert c.rows[1][3] == ((3.0, 50.0), None)  # the literal reading's NaN amplitude
    assert c.rows[2][3] == ((5.0, 0.0), None)  # no literal row for 100 t
    assert pv.comparison(None) is None and pv.comparison(_forensic().iloc[:0]) is None
    text = printed_markdown(_forensic(), _scores())
    assert "{" not in text and "}" not in text and "nan" not in text.lower().split()
    assert "Not computed" in printed_markdown(None) and "{" not in printed_markdown(None)
