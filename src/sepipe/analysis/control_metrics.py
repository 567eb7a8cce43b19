"""Metrics of the oscillation-control runs (``control.actuator``, :mod:`sepipe.pipeline.control_run`) and of
the free runs they are compared with. Thesis units (km, h, m/s, kW, GJ).

The station's oscillation is its displacement minus its equilibrium: for a controlled run the equilibrium for
the current actuator position (``station_quasi_static``), for a free one the ``station_equilibrium_km``
attribute. Runs shorter than a window give NaN for it.
"""
from __future__ import annotations

import numpy as np
import yaml

COLUMNS = ("control_actuator", "control_gain", "control_delay_s", "closed_loop_damping",
           "closed_loop_max_growth_per_s", "amplitude_24h_km", "amplitude_72h_km", "amplitude_end_km",
           "time_below_1km_h",
           "peak_stroke_km", "peak_rate_m_s", "peak_power_kW", "actuator_work_GJ", "anchor_work_GJ",
           "rate_limited_fraction", "stroke_limited_fraction", "stroke_exceeded", "rate_exceeded",
           "control_gain_optimal", "max_stroke_km", "max_rate_m_s", "centering_h")
SETTINGS = ("max_stroke_km", "max_rate_m_s", "centering_h")  # control.* keys of the run's config, as columns
WINDOWS_H = (24.0, 72.0)
SETTLED_KM = 1.0


def station_oscillation(ds) -> np.ndarray:
    """Station displacement minus its (current) equilibrium (km), along time."""
    ref = ds["station_quasi_static"].values if "station_quasi_static" in ds else ds.attrs["station_equilibrium_km"]
    return ds["station_displacement"].values - ref


def control_metrics(ds) -> dict:
    """Amplitude at 24 h and 72 h and at the end of the run (largest |oscillation| over the first-mode period
    before), the time after which it stays below 1 km (NaN: not within the run), and the actuator's peak stroke, rate, power and its work."""
    t = ds["time"].values
    osc = np.abs(station_oscillation(ds))
    period_h = float(ds["period"].values[0])
    out = {"control_actuator": ds.attrs.get("control_actuator", "none")}
    for h in WINDOWS_H:
        sel = (t > h - period_h) & (t <= h + 1e-9)
        out[f"amplitude_{h:.0f}h_km"] = float(osc[sel].max()) if t[-1] >= h - 1e-9 and sel.any() else np.nan
    out["amplitude_end_km"] = float(osc[t > t[-1] - period_h].max())  # over the run's last first-mode period
    above = np.nonzero(osc >= SETTLED_KM)[0]
    out["time_below_1km_h"] = (0.0 if above.size == 0 else float(t[above[-1] + 1]) if above[-1] + 1 < t.size
                               else np.nan)
    controlled = "actuator_displacement" in ds
    nan = np.nan

    def attr(name):
        return float(ds.attrs[name]) if controlled else nan

    work = float(ds["actuator_work"].values[-1] / 1e9) if controlled else nan
    out.update({
        "control_gain": attr("control_gain"), "control_delay_s": attr("control_delay_s"),
        "closed_loop_damping": attr("closed_loop_damping"),
        "closed_loop_max_growth_per_s": attr("closed_loop_max_growth_per_s"),
        "peak_stroke_km": float(np.abs(ds["actuator_displacement"]).max()) if controlled else nan,
        "peak_rate_m_s": float(np.abs(ds["actuator_rate"]).max()) if controlled else nan,
        "peak_power_kW": float(np.abs(ds["actuator_power"]).max() / 1e3) if controlled else nan,
        "actuator_work_GJ": work,
        "anchor_work_GJ": work if out["control_actuator"] == "anchor" else nan,  # the first version's name
        "rate_limited_fraction": attr("rate_limited_fraction"),
        "stroke_limited_fraction": attr("stroke_limited_fraction"),
        "stroke_exceeded": attr("stroke_exceeded"), "rate_exceeded": attr("rate_exceeded"),
        "control_gain_optimal": attr("control_gain_optimal"),
    })
    control = yaml.safe_load(ds.attrs["config_yaml"]).get("control", {}) if controlled and "config_yaml" in ds.attrs \
        else {}
    out.update({key: float(control[key]) if key in control else nan for key in SETTINGS})
    return out
