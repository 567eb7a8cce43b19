"""The tides study's records (sepipe.analysis.tide_verdicts) by value on hand-made tables, and its section's
rendering (sepipe.rendering.report.tides) for unfilled fields; the taper <-> characteristic height relation."""
import math

import numpy as np
import pandas as pd
import pytest

from sepipe.analysis import tide_study, tide_verdicts as tv
from sepipe.rendering.report.tides import tides_markdown

LINES = {"M2": 12.42, "K1": 23.93, "S2": 12.0}


def _pearson(scale_fine=1.0):
    """Three tapers x N = 4, 6: a lateral mode 10, 12.2, 14 h (crosses S2 between tapers 1.5 and 2, M2 between 2
    and 4), the
    out-of-plane pendulum 23.0, 23.5, 23.8 h (below K1 everywhere); amplitudes grow with the taper."""
    rows = []
    for n, f in ((4, 1.0), (6, scale_fine)):
        for taper, lat, oop in ((1.5, 10.0, 23.0), (2.0, 12.2, 23.5), (4.0, 14.0, 23.8)):
            for point in ("station", "counterweight"):
                for direction in ("radial", "out_of_plane"):
                    for line, lp in LINES.items():
                        amp = taper * (10.0 if (direction, line) == ("out_of_plane", "K1") else 0.1)
                        amp *= 2.0 if point == "counterweight" else 1.0
                        rows.append({"taper_ratio": taper, "char_height_km": 1000.0, "counterweight_t": 300.0,
                                     "n_modes": n, "preset": "earth", "station_t": 200.0,
                                     "epoch": "2030-01-01T00:00:00", "longitudinal_h": 5.0 * f,
                                     "pendulum_h": 150.0, "lateral_h": lat, "out_of_plane_h": oop,
                                     "out_of_plane_2_h": 9.0, "point": point, "direction": direction,
                                     "line": line, "line_period_h": lp, "amplitude_km": amp * f})
    return pd.DataFrame(rows)


def test_convergence_is_the_largest_change_between_the_two_resolutions():
    c = tv.convergence(_pearson(scale_fine=1.001))
    assert (c.n_coarse, c.n_fine) == (4, 6)
    assert c.period_change == pytest.approx(0.001 / 1.001, rel=1e-9)  # the longitudinal period moved by 0.1 %
    assert c.amplitude_change == pytest.approx(0.001 / 1.001, rel=1e-9)


def test_crossings_are_interpolated_in_log_taper():
    cr = tv.crossings(_pearson())
    assert [(c.mode, c.line) for c in cr] == [("first lateral", "S2"), ("first lateral", "M2")]
    for c, lp, (t0, t1, p0, p1) in zip(cr, (12.0, 12.42), ((1.5, 2.0, 10.0, 12.2), (2.0, 4.0, 12.2, 14.0))):
        want = math.exp(math.log(t0) + (lp - p0) / (p1 - p0) * (math.log(t1) - math.log(t0)))
        assert c.taper == pytest.approx(want, rel=1e-12) and c.line_period_h == lp


def test_pearson_record():
    rec = tv.pearson(_pearson(), preset_taper=4.0)
    assert [c.line for c in rec.below] == ["S2", "M2"] and rec.above == ()  # both crossings below 3 (1.94, 2.18)
    assert rec.k1_growth == pytest.approx(4.0 / 1.5)
    top = rec.largest[-1]  # the highest taper: K1 out of the plane at the counterweight
    assert (top.taper, top.point, top.direction, top.line, top.amplitude_km) == (4.0, "counterweight", "out_of_plane",
                                                                                   "K1", 80.0)
    assert top.k1_detuning_pct == pytest.approx(100 * (23.93 - 23.8) / 23.93)
    assert rec.preset_beat_days == pytest.approx(1 / abs(1 / 23.8 - 1 / 23.93) / 24)
    assert rec.k1_dominates and rec.below_k1


def test_detuning_record():
    t = pd.DataFrame([
        {"key": "counterweight.scale", "value": v, "baseline": 1.0, "out_of_plane_h": 23.6 - 0.1 * v,
         "amplitude_km": a, "halving": h} for v, a, h in ((1.0, 20.0, 0), (2.0, 12.0, 0), (3.0, 9.0, 0), (2.5, 10.0, 1))
    ] + [{"key": "ribbon.length_km", "value": v, "baseline": 1e5, "out_of_plane_h": 23.6, "amplitude_km": a,
          "halving": 0} for v, a in ((9e4, 19.0), (1e5, 20.0))])
    cw, length = tv.detuning(t)
    assert (cw.value, cw.lo, cw.hi, cw.amplitude_km, cw.out_of_plane_h) == (2.5, 1.0, 3.0, 20.0, 23.35)
    assert length.value is None and (length.amplitude_lo_km, length.amplitude_hi_km) == (19.0, 20.0)


def test_month_record_and_its_change():
    m = pd.DataFrame([{"n_modes": n, "excursion_station_out_of_plane_km": x, "tide_station_out_of_plane_K1_km": k}
                      for n, x, k in ((12, 50.5, 30.0), (8, 50.0, 30.0))])
    out = tv.month(m)
    assert list(out.index[:2]) == [8, 12] and out.loc[12, "station_out_of_plane"] == 50.5
    assert out.loc["change", "station_out_of_plane"] == pytest.approx(0.5 / 50.5)
    assert tv.month(pd.DataFrame([{"n_modes": 8}])).empty


def test_section_has_no_unfilled_field():
    det = pd.DataFrame([{"key": "counterweight.scale", "value": v, "baseline": 1.0, "out_of_plane_h": 23.5,
                         "amplitude_km": a, "halving": h} for v, a, h in ((1.0, 20.0, 0), (3.0, 9.0, 0), (2.5, 10.0, 1))])
    month = pd.DataFrame([{"n_modes": n, "duration_h": 720.0, **{f"excursion_{p}_{d}_km": 1.0 for p in ("station", "counterweight")
                                            for d in ("displacement", "along_track", "out_of_plane")}}
                          for n in (8, 12)])
    for m in (month, None):
        text = tides_markdown(_pearson(), det, m, {"periods": "a.png", "response": "b.png"})
        assert "{" not in text and "}" not in text
        assert "## The Moon's and the Sun's tides" in text
        assert m is None or "30 days from the epoch" in text


@pytest.mark.parametrize("taper", [1.5, 3.0, 5.676, 12.0])
def test_char_height_inverts_eq_2_12(taper):
    """h of a taper ratio, put back into eq. 2.12, gives the ratio (1e-12)."""
    R, RG, eps0 = 6378.0, 42164.17, 0.035
    h = tide_study.char_height_km(taper, R, RG, eps0)
    x = R / RG
    assert math.exp(R / (h * (1 + eps0)) * (1 - x) ** 2 * (1 + x / 2)) == pytest.approx(taper, rel=1e-12)
