"""The converged sensor-delay study's readings (sepipe.analysis.converged_delay_verdicts) by value, on small
hand-made tables whose answers are worked out by hand beside each assertion; and the rendering of the same
records leaves no template field unfilled."""
from __future__ import annotations

import math

import pandas as pd
import pytest

from sepipe.analysis import converged_delay_verdicts as cdv
from sepipe.rendering.report.control_delay import converged_caveat, delay_markdown

NAN = math.nan


def _converged() -> pd.DataFrame:
    rows = []
    for site, d, growths, limit, conv, pred in (("anchor", 10.0, (0.1884, 0.1814, 0.1790), 0.1778, 1, 0.1776),
                                                ("anchor", 0.1, (0.25, 0.22, 0.20), 0.20, 0, 0.1776),
                                                ("counterweight", 1000.0, (0.5, 0.505, 0.51), 0.51, 0, 1.02)):
        for n, g in zip((500, 1000, 2000), growths):
            rows.append(dict(actuator=site, delay_s=d, n_elements=n, max_growth_per_h=g, limit_per_h=limit,
                             order=1.6, converged=conv, predicted_per_h=pred, growth_period_min=0.4,
                             predicted_period_min=0.36))
    return pd.DataFrame(rows)


def _resolution() -> pd.DataFrame:
    rows = [("anchor", "assumed_modes", "legendre_log", 12, -0.012, 0.54), ("anchor", "assumed_modes", "sine", 150,
                                                                            0.198, 0.31),
            ("anchor", "fem", "hat", 4000, 0.1789, 0.016), ("counterweight", "assumed_modes", "legendre_log", 12,
                                                           -0.02, 2.5)]
    return pd.DataFrame(rows, columns=["actuator", "method", "basis", "resolution", "max_growth_per_h", "servo_lag_s"])


def _first() -> pd.DataFrame:
    rows = [("anchor", 0.0, 4, "lagged", 1.0, 0.1), ("anchor", 1.0, 4, "lagged", 0.99, 0.1),
            ("anchor", 1.0, 4, "ideal", 0.999, 0.1), ("anchor", 1.0, 1, "ideal", 0.9995, -1e-6),
            ("anchor", 100.0, 1, "ideal", 0.8, -2e-6), ("counterweight", 0.0, 4, "lagged", 0.2, 0.1),
            ("counterweight", 1.0, 4, "lagged", 0.19, 0.1), ("counterweight", 100.0, 1, "ideal", 0.1, -3e-6),
            ("anchor", 0.0, 4, "lagged", 5.0, 0.1)]
    df = pd.DataFrame(rows, columns=["actuator", "delay_s", "stages", "servo", "decay_rate_per_h", "max_growth_per_h"])
    return df.assign(n_modes=[12] * 8 + [6])  # the last row at a coarser N, ignored


def _margins() -> pd.DataFrame:
    return pd.DataFrame([dict(actuator=a, error=e, sign=s, n_modes=n, margin=(m if (e == "kb_error") == (s < 0)
                                                                                else NAN))
                         for a, m in (("anchor", 0.0613), ("counterweight", 0.555))
                         for e in ("kb_error", "sensor_gain_error") for s in (-1, 1) for n in (6, 12)])


def test_converged():
    c = cdv.converged(_converged())
    assert [r[6] for r in c.rows] == [True, False, True]  # the counterweight's three lie within 1.96 %
    assert c.agree == (pytest.approx(100 * (0.1778 / 0.1776 - 1)),)
    assert c.unconverged == ({"name": "anchor", "delay": 0.1, "growth": 0.20},) and c.need == pytest.approx(200000)
    assert c.long == ({"name": "counterweight", "delay": 1000.0, "growth": 0.51},)  # 50 % below the continuum
    assert c.mesh_max == 2000 and c.rows[0][2] == (500, 1000, 2000)
    assert cdv.predictions(_converged()) == (("anchor", 0.1776, pytest.approx(60 / 0.1776)),
                                             ("counterweight", 1.02, pytest.approx(60 / 1.02)))


def test_resolution_first_controller_margins():
    r = cdv.resolution(_resolution(), _converged())
    # both the sine basis (0.198) and the FEM (0.1789) above the converged 0.1778 at 10 s
    assert r.compare == {"n_sine": 150, "sine": 0.198, "n_fem": 4000, "fem": 0.1789,
                         "diff_pct": pytest.approx(100 * (0.198 / 0.1789 - 1)), "above": "above", "limit": 0.1778}
    # one row per (method, basis, N) in order of appearance; the counterweight has no FEM row
    assert r.rows[0] == ("assumed_modes", "legendre_log", 12, (-0.012, 0.54), (-0.02, 2.5))
    assert r.rows[-1] == ("fem", "hat", 4000, (0.1789, 0.016), None)
    f = cdv.first_modes(_first(), _resolution())
    assert f.n == 12 and f.lags == {"anchor": 0.54, "counterweight": 2.5}
    assert (f.servo["a1_lag"], f.servo["a1_ideal"], f.servo["c1_lag"]) == (
        pytest.approx(-1.0), pytest.approx(-0.1), pytest.approx(-5.0))
    assert math.isnan(f.servo["a3_lag"])  # no 3 s row
    assert f.rows[0] == ("anchor", 0.0, 1.0, 0.0, 0.0, 0.0) and f.rows[1][3:5] == (pytest.approx(-1.0),
                                                                                  pytest.approx(-0.1))
    k = cdv.controller(_first(), _converged())
    # one lag: the largest growth -1e-6 1/h up to 100 s, against the converged four-lag 0.1778 1/h at 10 s
    assert k.check == {"worst": -1e-6, "delay_max": 100.0, "four": 0.1778, "delay_four": 10.0}
    assert k.records == ({"name": "anchor", "delay": 100.0, "keep_pct": pytest.approx(80.0)},
                         {"name": "counterweight", "delay": 100.0, "keep_pct": pytest.approx(50.0)})
    m = cdv.margins(_margins())
    assert m.ns == (6, 12) and m.records[0] == {"name": "anchor", "kb": pytest.approx(6.13), "tg": pytest.approx(6.13)}
    assert m.rows[0] == ("anchor", "kb_error", True, 6, pytest.approx(6.13)) and math.isnan(m.rows[2][-1])


def test_converged_caveat():
    tables = {"converged": _converged(), "first": _first(), "margins": _margins()}
    v = cdv.converged_caveat(tables)
    assert v.rates == ({"name": "anchor", "lo": 0.1778, "hi": 0.1778, "efold": pytest.approx(60 / 0.1778),
                        "d_lo": 10.0, "d_hi": 10.0},)  # the only converged row (by the table's flag)
    assert v.keep == (("anchor", pytest.approx(80.0)), ("counterweight", pytest.approx(50.0)))
    assert v.margins == ((pytest.approx(6.13), "anchor"), (pytest.approx(55.5), "counterweight"))
    assert cdv.converged_caveat({**tables, "margins": pd.DataFrame()}) is None and cdv.converged_caveat(None) is None


def test_the_rendering_fills_every_field():
    tables = {"converged": _converged(), "resolution": _resolution(), "first": _first(), "margins": _margins()}
    for text in (delay_markdown(tables), converged_caveat(tables)):
        assert "{" not in text and "}" not in text
