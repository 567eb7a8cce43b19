"""The control section's reading of the closed-loop locus (sepipe.analysis.locus_verdicts) by value, on a small
hand-made locus whose answers are worked out by hand beside each assertion; and the rendering of the same
records leaves no template field unfilled."""
from __future__ import annotations

import math

import pandas as pd
import pytest

from sepipe.analysis import locus_verdicts as lv
from sepipe.rendering.report.control_locus import _locus

NAN, INF = math.nan, math.inf
BEST = {"anchor": {"best_gain": 0.1, "period_h": NAN, "damping": NAN, "decay_rate_per_h": NAN},
        "counterweight": {"best_gain": 1.8, "period_h": 6.0, "damping": 0.9, "decay_rate_per_h": 0.25}}


def _locus_rows() -> pd.DataFrame:
    rows = [(1, 0.0, 5.0, 0.0, 0.0), (1, 0.01, 5.0, 0.1, 0.1), (1, 0.1, INF, 1.0, 1.0), (1, 1.0, 6.0, 0.5, 0.5),
            (1, 10.0, 80.0, 0.05, 0.02), (2, 0.0, 1.5, 0.0, 0.0), (2, 0.01, 1.5, 0.01, 0.01),
            (2, 0.1, 1.5, 0.2, 0.3), (2, 1.0, 1.5, 0.3, 0.4), (2, 10.0, 1.5, 0.1, 0.2)]
    return pd.DataFrame(rows, columns=["mode", "gain", "period_h", "damping", "decay_rate_per_h"]).assign(
        actuator="anchor")


def test_helpers():
    rows = _locus_rows()
    assert lv.at(rows, 1, 0.09)["gain"] == 0.1 and lv.at(rows, 1, 0.02)["gain"] == 0.01  # nearest in log gain (0.04 would be nearer 0.1)
    assert lv.at(rows, 3, 1.0) is None and lv.at(rows, 1, 0.0) is None
    assert lv.tau(0.5) == 2.0 and math.isnan(lv.tau(0.0))
    # the gain table has no first mode: the locus' nearest point (g = 0.1)
    assert lv.first_at(rows, BEST["anchor"]) == {"period_h": INF, "damping": 1.0, "decay_rate_per_h": 1.0}
    assert lv.locus_of(rows, "counterweight").empty and lv.locus_of(None, "anchor").empty
    assert lv.slowest_mode(rows, "anchor", BEST["anchor"]) == {"name": "anchor", "mode": 2, "rate": 0.3,
                                                               "first": 1.0}
    assert lv.slowest_mode(rows, "anchor", {"best_gain": 10.0}) is None  # mode 1 (0.02 1/h) is the slowest


def test_locus_actuator_overdamped_and_tuned():
    v = lv.locus_actuator(_locus_rows(), BEST["anchor"], "anchor")
    assert (v.periods, v.period_0, v.best, v.zeta, v.critical, v.rate) == ((5.0, 1.5), 5.0, 0.1, 1.0, True, 1.0)
    assert (v.tau_h, v.tau_min, v.tau_periods) == (1.0, 60.0, 0.2)
    assert (v.lo_gain, v.lo_zeta, v.lo_tau) == (0.01, 0.1, 10.0)  # a tenth of g*
    assert (v.shape, v.over_lo, v.over_hi, v.over_rate) == ("overdamped", 0.1, 0.1, 1.0)
    assert v.one == {"one_zeta": 0.5, "one_rate": 0.5, "one_slower": 2.0}
    # at g = 10 the period is 80 h, over ten open-loop first periods (50 h)
    assert (v.large, v.hi_gain, v.hi_period, v.hi_tau) == ("anchor_mode", 10.0, 80.0, 50.0)
    assert v.others == ({"mode": 2, "period": 1.5, "zeta": 0.2, "tau": pytest.approx(1 / 0.3), "zeta_max": 0.3,
                         "gain_max": 1.0},) and v.others_less
    rows = _locus_rows()
    rows.loc[2, ["period_h", "damping"]] = (5.5, 0.6)  # no longer overdamped; the peak inside the gain range
    t = lv.locus_actuator(rows, {"best_gain": 0.1, "decay_rate_per_h": NAN}, "anchor")
    assert (t.shape, t.zeta_max, t.gain_max, t.critical, t.others_less) == ("tuned", 0.6, 0.1, False, True)
    assert lv.locus_actuator(rows, None, "anchor") is None
    assert lv.locus_actuator(rows, {"best_gain": 1.0}, "anchor").one is None  # g* = 1


def test_locus_summary():
    s = lv.locus_summary(_locus_rows(), BEST)
    assert (s.names, s.modes) == (("anchor", "counterweight"), (2,))
    assert s.rows[0] == ("anchor", 0.1, INF, 1.0, 1.0, 1.0, (1.0, 0.1), (0.2,))
    assert s.rows[1] == ("counterweight", 1.8, 6.0, 0.9, 0.25, 4.0, None, (None,))  # no locus rows
    assert s.compare == {"fast": "anchor", "slow": "counterweight", "ratio": 4.0, "fast_tau": 1.0, "slow_tau": 4.0}
    assert lv.locus_summary(_locus_rows(), {"anchor": BEST["anchor"]}).compare is None
    assert lv.locus_summary(_locus_rows(), {}).rows == (("anchor",),)
    assert lv.locus_summary(None, {}) is None


def test_the_rendering_fills_every_field():
    for best in (BEST, {"anchor": BEST["anchor"]}, {}):
        text = "\n\n".join(_locus(_locus_rows(), best))
        assert "{" not in text and "}" not in text
