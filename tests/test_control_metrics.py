"""sepipe.analysis.control_metrics on hand-made datasets: windows, the settling time and the actuator peaks."""
import numpy as np
import pytest
import xarray as xr

from sepipe.analysis.control_metrics import control_metrics


def _run(osc_km, controlled=True, period_h=6.0, dt_h=0.5):
    t = np.arange(osc_km.size) * dt_h
    data = {"station_displacement": ("time", osc_km + 3.0), "period": ("mode", [period_h])}
    attrs = {"station_equilibrium_km": 3.0}
    if controlled:
        b = 0.1 * np.sin(t)
        data.update({"station_quasi_static": ("time", np.full(t.size, 3.0)), "actuator_displacement": ("time", b),
                     "actuator_rate": ("time", 2.0 * np.cos(t)), "actuator_power": ("time", -5e5 * np.cos(t) ** 2),
                     "actuator_work": ("time", -np.linspace(0, 2e9, t.size))})
        attrs.update({"control_actuator": "anchor", "control_gain": 0.2, "control_delay_s": 0.0,
                      "closed_loop_damping": 0.9, "closed_loop_max_growth_per_s": -1e-6,
                      "rate_limited_fraction": 0.25, "stroke_limited_fraction": 0.0,
                      "stroke_exceeded": 0, "rate_exceeded": 1, "control_gain_optimal": 1,
                      "config_yaml": "control: {max_stroke_km: 100.0, max_rate_m_s: 20.0, centering_h: 24.0}"})
    return xr.Dataset(data, coords={"time": t}, attrs=attrs)


def test_windows_settling_and_peaks():
    t = np.arange(0, 80.5, 0.5)
    osc = 40.0 * np.exp(-t / 5.0) * np.cos(2 * np.pi * t / 6.0)
    m = control_metrics(_run(osc))
    assert m["amplitude_24h_km"] == pytest.approx(np.abs(osc[(t > 18) & (t <= 24)]).max())
    assert m["amplitude_72h_km"] == pytest.approx(np.abs(osc[(t > 66) & (t <= 72)]).max())
    last = t[np.abs(osc) >= 1.0].max()
    assert m["time_below_1km_h"] == pytest.approx(last + 0.5)
    assert m["peak_stroke_km"] == pytest.approx(0.1, rel=1e-3) and m["peak_rate_m_s"] == pytest.approx(2.0)
    assert m["peak_power_kW"] == pytest.approx(500.0) and m["anchor_work_GJ"] == pytest.approx(-2.0)
    assert m["actuator_work_GJ"] == m["anchor_work_GJ"] and m["rate_limited_fraction"] == 0.25
    assert m["max_stroke_km"] == 100.0 and m["centering_h"] == 24.0 and m["control_gain_optimal"] == 1.0
    assert m["rate_exceeded"] == 1.0 and m["control_actuator"] == "anchor"


def test_free_run_never_settling_and_short_runs():
    t = np.arange(0, 30.5, 0.5)
    m = control_metrics(_run(40.0 * np.cos(t), controlled=False))
    assert np.isnan(m["time_below_1km_h"]) and np.isnan(m["amplitude_72h_km"])  # never below; run ends at 30 h
    assert m["amplitude_24h_km"] == pytest.approx(40.0, rel=1e-2)
    assert m["control_actuator"] == "none" and np.isnan(m["peak_stroke_km"])
