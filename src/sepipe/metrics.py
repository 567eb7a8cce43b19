"""Period and amplitude of a sampled oscillation (thesis Tables 4.1-4.4)."""
from __future__ import annotations

import numpy as np


def period_from_crossings(t, x, hysteresis: float = 0.2) -> float:
    """Mean period from upward crossings of the signal mean (same units as ``t``); NaN if < 2 crossings.

    A crossing counts only after the signal has been below mean - hysteresis * half-range, so ripple from
    higher modes does not add spurious crossings. Crossing times are linearly interpolated.
    """
    t = np.asarray(t, float)
    x = np.asarray(x, float)
    mean = 0.5 * (x.max() + x.min())
    half = 0.5 * (x.max() - x.min())
    if half <= 0:
        return float("nan")
    lo = mean - hysteresis * half
    armed = False
    times = []
    for k in range(1, x.size):
        if x[k] < lo:
            armed = True
        if armed and x[k - 1] < mean <= x[k]:
            times.append(t[k - 1] + (mean - x[k - 1]) * (t[k] - t[k - 1]) / (x[k] - x[k - 1]))
            armed = False
    if len(times) < 2:
        return float("nan")
    return float((times[-1] - times[0]) / (len(times) - 1))


def oscillation(t, x) -> dict:
    """min, max, amplitude = half peak-to-peak, mean, and period of ``x(t)``."""
    x = np.asarray(x, float)
    return {
        "min": float(x.min()),
        "max": float(x.max()),
        "amplitude": float(0.5 * (x.max() - x.min())),
        "mean": float(x.mean()),
        "period": period_from_crossings(t, x),
    }


def run_metrics(ds) -> dict:
    """Metrics of one run dataset in thesis units: station and counterweight (km, h), first mode (h)."""
    out = {}
    t = ds["time"].values
    for name, var in (("station", "station_displacement"), ("counterweight", "counterweight_displacement"),
                      ("upper", "upper_displacement"), ("station_geo", "station_above_geo")):
        m = oscillation(t, ds[var].values)
        out.update({f"{name}_{k}_{'h' if k == 'period' else 'km'}": v for k, v in m.items()})
    out["first_mode_period_h"] = float(ds["period"].values[0])
    out["station_equilibrium_km"] = float(ds.attrs["station_equilibrium_km"])
    return out
