"""The control section's reading of the closed-loop locus and of the sensor-delay table
(sepipe.analysis.locus_verdicts, sepipe.analysis.delay_verdicts) by value, on a small hand-made locus and delay
table whose answers are worked out by hand beside each assertion; and the rendering of the same
records leaves no template field unfilled."""
from __future__ import annotations

import math

import pandas as pd
import pytest

from sepipe.analysis import delay_verdicts as dv
from sepipe.analysis import locus_verdicts as lv
from sepipe.rendering.report.control_locus import _delay, _locus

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
    assert lv.at(rows, 1, 0.09)["gain"] == 0.1 and lv.at(rows, 1, 0.02)["gain"] == 0.01  # nearest in log gain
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


def _delay_rows() -> pd.DataFrame:
    rows = []
    for n, growth in ((12, (-1.0, -0.5, 0.001, 0.2)), (24, (-1.0, 0.002, 0.003, 0.25))):
        for d, decay, g in zip((0.0, 1.0, 3.0, 10.0), (1.0, 0.98, 0.95, 0.5), growth):
            rows.append(dict(actuator="anchor", delay_s=d, n_modes=n, gain=0.18, damping=0.5, decay_rate_per_h=decay,
                             max_growth_per_h=g, growth_period_min=5.0))
    return pd.DataFrame(rows)


def _recs() -> pd.DataFrame:
    """Run records (sepipe.analysis.control_runs.run_records' columns that the delay reading uses): the nominal
    anchor run and one with a 3 s delay whose model grows at 0.001 1/h."""
    base = dict(case="control_offset", actuator="anchor", counterweight_scale=1.0, duration_h=96.0, n_modes=12,
                optimal=True, default_limits=True, amplitude_72h_km=0.04)
    return pd.DataFrame([dict(base, name="anchor", delay=0.0, nominal=True, time_below_1km_h=10.0,
                              closed_loop_max_growth_per_s=-1e-4),
                         dict(base, name="anchor_delay", delay=3.0, nominal=False, time_below_1km_h=NAN,
                              closed_loop_max_growth_per_s=0.001 / 3600, amplitude_72h_km=0.5)])


def test_delay_table():
    t = dv.delay_table(_delay_rows(), _recs())
    assert (t.ns, t.names, t.duration_h, t.runs_n) == ((12, 24), ("anchor",), 96.0, (12,))
    assert t.rows[0] == ("anchor", 0.0, 0.18, ((0.5, 1.0), (0.5, 1.0)), ((-1.0, 5.0, False), (-1.0, 5.0, False)))
    # N = 12 grows from 3 s, N = 24 from 1 s; faster than one e-folding in 96 h (0.0104 1/h) from 10 s
    assert [(o["n"], o["delay"], o["fast"]["delay"]) for o in t.onsets] == [(12, 3.0, 10.0), (24, 1.0, 10.0)]
    # 1 s: the sign differs (0.002 at N = 24), 3 s: a factor 3 > 2; the larger growth (0.003 1/h) is shown
    assert t.resolution == ({"name": "anchor", "delay": 3.0, "growth_lo": 0.001, "growth_hi": 0.003, "n_lo": 12,
                             "n_hi": 24},)
    f = t.first  # at N = 12: the run's 3 s changes the decay rate by -5 %, 10 s by -50 %
    assert f.short == ({"name": "anchor", "delay": 3.0, "change": pytest.approx(-5.0)},) and not f.affected
    assert f.within == ({"name": "anchor", "delay": 3.0},) and f.long[0]["change"] == pytest.approx(-50.0)
    (run,) = t.runs
    assert (run["run"], run["growth"], run["t0"], run["a72_0"]) == ("anchor_delay", "grows", 10.0, 0.04)
    assert run["factor"] == pytest.approx(math.exp(0.001 * 96))
    calm = dv.delay_table(_delay_rows().assign(max_growth_per_h=-1.0), _recs().iloc[:1])
    assert calm.onsets[0] == {"name": "anchor", "n": 12, "grows": False, "delay": 10.0}
    assert calm.resolution == () and calm.runs == () and calm.first.short[0]["delay"] == 1.0  # the shortest
    assert dv.delay_table(_delay_rows().query("n_modes == 12"), _recs()).resolution is None
    assert dv.delay_table(None, _recs()) is None


def test_the_delay_rendering_fills_every_field():
    for delay, recs in ((_delay_rows(), _recs()), (_delay_rows().assign(max_growth_per_h=-1.0), _recs().iloc[:0])):
        text = _delay(delay, recs)
        assert "{" not in text and "}" not in text
