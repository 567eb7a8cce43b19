"""Issue 27: the converged sensor-delay section of report/STUDIES.md and its figures follow the tables
(sepipe.rendering.report.control_delay, sepipe.rendering.control_delay_figures), on synthetic tables."""
import pandas as pd

from sepipe.rendering.control_delay_figures import plot_delay, plot_tradeoff
from sepipe.rendering.report.control_delay import delay_markdown


def _tables():
    conv = []
    for site, pred, vals in (("anchor", 0.1776, {10.0: (0.1884, 0.1814, 0.1790), 0.1: (0.25, 0.22, 0.20)}),
                             ("counterweight", 1.017, {10.0: (1.58, 1.236, 1.114)})):
        for d, v in vals.items():
            for n, g in zip((500, 1000, 2000), v):
                conv.append({"actuator": site, "delay_s": d, "gain": 0.18, "n_elements": n, "servo": "ideal",
                             "max_growth_per_h": g, "growth_period_min": 0.36, "servo_lag_s": 0.0, "states": 9,
                             "complete": 0, "predicted_per_h": pred, "predicted_period_min": 0.36,
                             "limit_per_h": 0.1778 if site == "anchor" and d == 10 else v[-1],
                             "order": 1.6 if d == 10 and site == "anchor" else float("nan"),
                             "converged": int(site == "anchor" and d == 10)})
    res = pd.DataFrame([{"actuator": a, "method": m, "basis": b, "resolution": n, "gain": 0.18,
                         "max_growth_per_h": g, "growth_period_min": 1.0, "servo_lag_s": lag, "states": 10,
                         "complete": 1}
                        for a in ("anchor", "counterweight")
                        for m, b, n, g, lag in (("assumed_modes", "legendre_log", 12, -0.012, 0.54),
                                                ("assumed_modes", "sine", 150, 0.198, 0.31),
                                                ("fem", "hat", 4000, 0.1789, 0.016))])
    first = []
    for site, base in (("anchor", 1.205), ("counterweight", 0.1838)):
        for k in (4, 1):
            for d in (0.0, 1.0, 3.0, 100.0):
                for servo in ("lagged", "ideal"):
                    if servo == "ideal" and d == 0:
                        continue
                    first.append({"actuator": site, "delay_s": d, "n_modes": 12, "stages": k, "servo": servo,
                                  "gain": 0.18, "decay_rate_per_h": base * (1 - 0.001 * d - (0.01 if servo ==
                                                                                          "lagged" and d else 0)),
                                  "damping": 0.5, "period_h": 5.0,
                                  "max_growth_per_h": -1e-6 if k == 1 else 0.18})
    margins = pd.DataFrame([{"actuator": a, "error": e, "sign": s, "n_modes": 12, "gain": 0.18,
                             "margin": (m if (e == "kb_error") == (s < 0) else float("nan"))}
                            for a, m in (("anchor", 0.0613), ("counterweight", 0.555))
                            for e in ("kb_error", "sensor_gain_error") for s in (-1, 1)])
    return {"converged": pd.DataFrame(conv), "resolution": res, "first": pd.DataFrame(first), "margins": margins}


def test_the_section_reports_convergence_and_the_prediction():
    out = delay_markdown(_tables(), {"delay_growth": "g.png", "delay_tradeoff": "t.png"})
    assert "### The sensor delay, converged in the resolution" in out
    assert "| anchor | 10  | 500 / 1000 / 2000 | 0.1884 / 0.1814 / 0.1790 | 0.1778 | 1.60 | yes | 0.1776 | +0.1 |" \
        in out
    assert "to 0.1 to 0.1 %" in out  # the one converged row: 0.1778 against 0.1776
    assert "the anchor at 0.1 s (0.2 1/h on the finest mesh)" in out and "the counterweight at 10 s" in out
    assert "200000 elements" in out  # 20000 s / 0.1 s
    assert "0.54 s for the anchor, 0.54 s for the counterweight at N = 12" in out
    assert "the anchor at k_b 6.1 % low or a tension gain 6.1 % high" in out
    assert "![largest growth rate against the sensor delay](g.png)" in out and "(t.png)" in out


def test_a_missing_table_says_so():
    tables = _tables()
    tables["margins"] = pd.DataFrame()
    assert "_Not computed: the converged delay tables" in delay_markdown(tables)
    assert "_Not computed" in delay_markdown(None)


def test_the_figures_are_written(tmp_path):
    t = _tables()
    for path in (plot_delay(t["converged"], tmp_path / "growth.png"), plot_tradeoff(t["first"], tmp_path / "t.png")):
        assert path.exists() and path.stat().st_size > 1000
