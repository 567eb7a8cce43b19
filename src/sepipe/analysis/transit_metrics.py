"""Metrics of a run with climbers in transit (``climber.motion=transit``, :mod:`sepipe.pipeline.transit_run`).

The station's motion splits into the quasi-static part (its equilibrium with the climbers held where they are,
``station_quasi_static``) and the dynamic part, ``station_displacement - station_quasi_static``: the
oscillation the climbers' motion excites. Thesis units (km, h, kN, kW, GJ). Runs without transits give NaN.
"""
from __future__ import annotations

import numpy as np
import yaml

COLUMNS = ("transit_end_h", "peak_dynamic_km", "residual_amplitude_km", "peak_displacement_km",
           "max_stress_ratio", "drive_peak_force_kN", "drive_peak_power_kW", "drive_work_GJ")


def last_arrival_h(ds) -> float:
    """Time (h) when the last climber has arrived and dwelt (from the stored config)."""
    c = yaml.safe_load(ds.attrs["config_yaml"])["climber"]
    trip_h = abs(c["end_km"] - c["start_km"]) / c["speed_km_h"] + c["ramp_min"] / 60.0
    return c["depart_h"] + (c["count"] - 1) * c["spacing_h"] + trip_h + c["dwell_h"]


def transit_metrics(ds) -> dict:
    """Peak and residual station oscillation, stress against design, and the drive's peaks and work.

    * ``peak_dynamic_km``: max |dynamic part| over the run;
    * ``residual_amplitude_km``: max |dynamic part| after the last arrival (the oscillation left about the final
      equilibrium; NaN if the run ends before the arrival);
    * ``peak_displacement_km``: max |station displacement - its initial value|;
    * ``max_stress_ratio``: the largest ribbon stress over the design stress E eps0;
    * ``drive_peak_force_kN``, ``drive_peak_power_kW``: largest |F|, |P| of any climber; ``drive_work_GJ``:
      the drives' total work at the end.
    """
    if ds.attrs.get("climber_motion") != "transit":
        return {k: float("nan") for k in COLUMNS}
    t = ds["time"].values
    station = ds["station_displacement"].values
    dyn = np.abs(station - ds["station_quasi_static"].values)
    end_h = last_arrival_h(ds)
    after = t >= end_h
    return {
        "transit_end_h": end_h,
        "peak_dynamic_km": float(dyn.max()),
        "residual_amplitude_km": float(dyn[after].max()) if after.any() else float("nan"),
        "peak_displacement_km": float(np.abs(station - station[0]).max()),
        "max_stress_ratio": (float(ds.attrs["max_stress_Pa"] / ds.attrs["design_stress_Pa"])
                             if "max_stress_Pa" in ds.attrs else float("nan")),  # a planar run has no stress
        "drive_peak_force_kN": float(np.abs(ds["drive_force"].values).max() / 1e3),
        "drive_peak_power_kW": float(np.abs(ds["drive_power"].values).max() / 1e3),
        "drive_work_GJ": float(ds["drive_work"].values[:, -1].sum() / 1e9),
    }
