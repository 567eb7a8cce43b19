"""Metrics of the oscillation-control runs (``control.actuator``, :mod:`sepipe.pipeline.control_run`) and of
the free runs they are compared with. Thesis units (km, h, m/s, kW, GJ).

The station's oscillation is its displacement minus its equilibrium: for a controlled run the equilibrium for
the current anchor position (``station_quasi_static``), for a free one the ``station_equilibrium_km``
attribute. Runs shorter than a window give NaN for it.
"""
from __future__ import annotations

import numpy as np

COLUMNS = ("control_actuator", "control_gain", "closed_loop_damping", "amplitude_24h_km", "amplitude_72h_km",
           "time_below_1km_h", "peak_stroke_km", "peak_rate_m_s", "peak_power_kW", "anchor_work_GJ",
           "stroke_exceeded", "rate_exceeded")
WINDOWS_H = (24.0, 72.0)
SETTLED_KM = 1.0


def station_oscillation(ds) -> np.ndarray:
    """Station displacement minus its (current) equilibrium (km), along time."""
    ref = ds["station_quasi_static"].values if "station_quasi_static" in ds else ds.attrs["station_equilibrium_km"]
    return ds["station_displacement"].values - ref


def control_metrics(ds) -> dict:
    """Amplitude at 24 h and 72 h (largest |oscillation| over the first-mode period before), the time after which
    it stays below 1 km (NaN: not within the run), and the actuator's peak stroke, rate, power and its work."""
    t = ds["time"].values
    osc = np.abs(station_oscillation(ds))
    period_h = float(ds["period"].values[0])
    out = {"control_actuator": ds.attrs.get("control_actuator", "none")}
    for h in WINDOWS_H:
        sel = (t > h - period_h) & (t <= h + 1e-9)
        out[f"amplitude_{h:.0f}h_km"] = float(osc[sel].max()) if t[-1] >= h - 1e-9 and sel.any() else np.nan
    above = np.nonzero(osc >= SETTLED_KM)[0]
    out["time_below_1km_h"] = (0.0 if above.size == 0 else float(t[above[-1] + 1]) if above[-1] + 1 < t.size
                               else np.nan)
    controlled = "anchor_displacement" in ds
    nan = np.nan
    out.update({
        "control_gain": float(ds.attrs["control_gain"]) if controlled else nan,
        "closed_loop_damping": float(ds.attrs["closed_loop_damping"]) if controlled else nan,
        "peak_stroke_km": float(np.abs(ds["anchor_displacement"]).max()) if controlled else nan,
        "peak_rate_m_s": float(np.abs(ds["anchor_rate"]).max()) if controlled else nan,
        "peak_power_kW": float(np.abs(ds["anchor_power"]).max() / 1e3) if controlled else nan,
        "anchor_work_GJ": float(ds["anchor_work"].values[-1] / 1e9) if controlled else nan,
        "stroke_exceeded": float(ds.attrs["stroke_exceeded"]) if controlled else nan,
        "rate_exceeded": float(ds.attrs["rate_exceeded"]) if controlled else nan,
    })
    return out
