"""Metrics of a planar run (``model.dynamics=planar``, :mod:`sepipe.pipeline.planar_run`). Degrees, hours, km.

Runs of the longitudinal model give NaN. Columns:

* ``pendulum_period_h``, ``out_of_plane_pendulum_period_h``, ``rigid_pendulum_period_h``: from the run's modes;
* ``libration_peak_deg`` / ``libration_peak_counterweight_deg``: largest |libration| of the station / the
  counterweight over the run; ``libration_min_deg``: the most westward (negative) station libration;
* ``libration_residual_pendulum_deg`` (station), ``libration_residual_pendulum_counterweight_deg``,
  ``libration_residual_modes_deg``: the free libration left after the last arrival (modal projection, see
  :func:`sepipe.pipeline.planar_run.residual_libration`);
* ``along_track_peak_km``: largest |along-track displacement| of the station;
* ``climber_angular_momentum_gain``: the climbers' angular-momentum change over m Omega (r_end^2 - r_start^2)
  with their actual radii (-); ``angular_momentum_balance_relative``: |dH - int tau dt| / max |int tau dt|.
"""
from __future__ import annotations

import numpy as np
import yaml

COLUMNS = ("pendulum_period_h", "out_of_plane_pendulum_period_h", "rigid_pendulum_period_h",
           "libration_peak_deg", "libration_peak_counterweight_deg", "libration_min_deg",
           "libration_residual_pendulum_deg", "libration_residual_pendulum_counterweight_deg",
           "libration_residual_modes_deg", "along_track_peak_km", "climber_angular_momentum_gain",
           "angular_momentum_balance_relative")


def planar_metrics(ds) -> dict:
    """The :data:`COLUMNS` of one run dataset (NaN for longitudinal runs and for what a run lacks)."""
    out = {k: float("nan") for k in COLUMNS}
    if ds.attrs.get("dynamics") != "planar":
        return out
    for key in ("pendulum_period_h", "out_of_plane_pendulum_period_h", "rigid_pendulum_period_h",
                "libration_residual_pendulum_deg", "libration_residual_pendulum_counterweight_deg",
                "libration_residual_modes_deg", "angular_momentum_balance_relative"):
        out[key] = float(ds.attrs.get(key, float("nan")))
    lib = ds["libration_station"].values
    out["libration_peak_deg"] = float(np.abs(lib).max())
    out["libration_min_deg"] = float(lib.min())
    out["libration_peak_counterweight_deg"] = float(np.abs(ds["libration_counterweight"].values).max())
    out["along_track_peak_km"] = float(np.abs(ds["station_along_track"].values).max())
    if "climber_angular_momentum" in ds:
        cfg = yaml.safe_load(ds.attrs["config_yaml"])
        Hc = ds["climber_angular_momentum"].values
        r = ds["climber_radius"].values * 1e3
        omega = 2.0 * np.pi / (float(cfg["constants"]["day_h"]) * 3600.0)  # rad/s, as the run's Params
        expected = np.sum(float(cfg["climber"]["mass_kg"]) * omega * (r[:, -1] ** 2 - r[:, 0] ** 2))
        out["climber_angular_momentum_gain"] = float(np.sum(Hc[:, -1] - Hc[:, 0]) / expected)
    return out
