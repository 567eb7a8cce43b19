"""Period and amplitude of a sampled oscillation (thesis Tables 4.1-4.4)."""
from __future__ import annotations

import numpy as np
from scipy.optimize import minimize_scalar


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


def _misfits(t, x, w):
    """Least-squares misfit of c + a cos(w t) + b sin(w t) to ``x`` (mean removed), for every w at once."""
    arg = np.outer(w, t)
    c, s = np.cos(arg), np.sin(arg)
    n = float(t.size)
    sc, ss = c.sum(1), s.sum(1)
    G = np.empty((w.size, 3, 3))
    G[:, 0, 0] = n
    G[:, 0, 1] = G[:, 1, 0] = sc
    G[:, 0, 2] = G[:, 2, 0] = ss
    G[:, 1, 1] = np.einsum("kt,kt->k", c, c)
    G[:, 2, 2] = np.einsum("kt,kt->k", s, s)
    G[:, 1, 2] = G[:, 2, 1] = np.einsum("kt,kt->k", c, s)
    rhs = np.stack([np.full(w.size, x.sum()), c @ x, s @ x], axis=1)
    coef = np.linalg.solve(G, rhs[..., None])[..., 0]
    return float(x @ x) - np.einsum("ki,ki->k", coef, rhs)


def _grid_misfits(t, x, w_lo: float, dw: float, size: int):
    """:func:`_misfits` on the grid ``w_lo + k dw``, k < ``size``, for uniformly sampled ``t``; None otherwise.

    On a uniform time grid (step dt) with dw dt = 2 pi / M for an integer M, the sums over t of x cos(w t),
    x sin(w t), cos, sin, cos^2, sin^2 and cos sin at every grid frequency are bins of three length-M FFTs
    (the last three through cos(2 w t), sin(2 w t)): O(M log M) instead of size x len(t) cosines and sines.
    The basis is taken about t[0] (same span of 1, cos, sin, so the same misfit). Agrees with :func:`_misfits`
    to round-off (relative 1e-12 of x . x); :func:`dominant_period` only takes its argmin from it.
    """
    n = t.size
    if n < 3:
        return None
    dt = (t[-1] - t[0]) / (n - 1)
    if not np.allclose(np.diff(t), dt, rtol=1e-9, atol=0.0):
        return None
    m_float = 2.0 * np.pi / (dw * dt)
    M = int(round(m_float))
    if M < max(n, 2 * size) or abs(m_float - M) > 1e-6 * M:
        return None
    phase = np.exp(-1j * w_lo * dt * np.arange(n))  # exp(-i w_lo tau_j), tau_j = t_j - t_0
    E = np.fft.fft(x * phase, M)[:size]  # sum_j x_j exp(-i w_k tau_j)
    S1 = np.fft.fft(phase, M)[:size]  # sum_j exp(-i w_k tau_j)
    S2 = np.fft.fft(phase * phase, M)[(2 * np.arange(size)) % M]  # sum_j exp(-2 i w_k tau_j)
    G = np.empty((size, 3, 3))
    G[:, 0, 0] = n
    G[:, 0, 1] = G[:, 1, 0] = S1.real
    G[:, 0, 2] = G[:, 2, 0] = -S1.imag
    G[:, 1, 1] = 0.5 * (n + S2.real)
    G[:, 2, 2] = 0.5 * (n - S2.real)
    G[:, 1, 2] = G[:, 2, 1] = -0.5 * S2.imag
    rhs = np.stack([np.full(size, x.sum()), E.real, -E.imag], axis=1)
    coef = np.linalg.solve(G, rhs[..., None])[..., 0]
    return float(x @ x) - np.einsum("ki,ki->k", coef, rhs)


def _grid_argmin(t, x, grid, w_lo: float, dw: float) -> int:
    """Index of the least misfit on ``grid`` (= np.arange(w_lo, w_hi, dw)): :func:`_misfits`' argmin.

    The FFT scan (:func:`_grid_misfits`) finds the candidates; every grid point within 1e-9 x . x of its
    minimum (far above its round-off) is then re-evaluated directly, so the index is the direct scan's.
    """
    fast = _grid_misfits(t, x, w_lo, dw, grid.size)
    if fast is None:
        return int(np.argmin(_misfits(t, x, grid)))
    near = np.flatnonzero(fast <= fast.min() + 1e-9 * float(x @ x))
    return int(near[np.argmin(_misfits(t, x, grid[near]))])


def dominant_period(t, x, shortest: float | None = None, longest: float | None = None) -> float:
    """Period of the sinusoid c + a cos(w t) + b sin(w t) that best fits ``x`` in least squares.

    A periodogram of the whole window (Lomb-Scargle in spirit): the misfit is scanned over w on a grid 5x
    finer than the window's Fourier resolution (normal equations, vectorised over w; on a uniform time grid
    the sums come from FFTs, :func:`_grid_misfits`, and the minimum is confirmed directly), then refined with a
    bounded scalar minimisation. Periods are sought between ``shortest`` (default 4 samples) and
    ``longest`` (default the window). Returns NaN for a constant signal.
    """
    t = np.asarray(t, float)
    x = np.asarray(x, float) - np.mean(x)
    if np.ptp(x) == 0.0:
        return float("nan")
    span = t[-1] - t[0]
    shortest = 4.0 * (t[1] - t[0]) if shortest is None else shortest
    longest = span if longest is None else longest
    w_lo, w_hi = 2 * np.pi / longest, 2 * np.pi / shortest
    grid = np.arange(w_lo, w_hi, 2 * np.pi / span / 5.0)
    k = _grid_argmin(t, x, grid, w_lo, 2 * np.pi / span / 5.0)
    lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, grid.size - 1)]
    res = minimize_scalar(lambda w: _misfits(t, x, np.array([w]))[0], bounds=(lo, hi), method="bounded",
                          options={"xatol": 1e-10})
    return float(2 * np.pi / res.x)


def oscillation(t, x) -> dict:
    """min, max, amplitude = half peak-to-peak, mean; period (dominant sinusoid) and crossing period."""
    x = np.asarray(x, float)
    return {
        "min": float(x.min()),
        "max": float(x.max()),
        "amplitude": float(0.5 * (x.max() - x.min())),
        "mean": float(x.mean()),
        "period": dominant_period(t, x),
        "crossing_period": period_from_crossings(t, x),
    }


def run_metrics(ds) -> dict:
    """Metrics of one run dataset in thesis units: station and counterweight (km, h), first mode (h)."""
    out = {}
    t = ds["time"].values
    for name, var in (("station", "station_displacement"), ("counterweight", "counterweight_displacement"),
                      ("upper", "upper_displacement")):
        m = oscillation(t, ds[var].values)
        out.update({f"{name}_{k}_{'h' if 'period' in k else 'km'}": v for k, v in m.items()})
    geo = ds["station_above_geo"].values  # the station signal shifted by a constant: extremes only
    out.update({"station_geo_min_km": float(geo.min()), "station_geo_max_km": float(geo.max()),
                "station_geo_mean_km": float(geo.mean())})
    out["first_mode_period_h"] = float(ds["period"].values[0])
    out["station_equilibrium_km"] = float(ds.attrs["station_equilibrium_km"])
    out["station_max_deviation_from_equilibrium_km"] = float(
        np.abs(ds["station_displacement"].values - out["station_equilibrium_km"]).max())
    out.update(tide_metrics(ds))
    return out


def tide_metrics(ds) -> dict:
    """A run with tides: the amplitude (km) of each displacement series at each tidal line it separates,
    ``tide_<series>_<line>_km`` (:mod:`sepipe.pipeline.environment_outputs`), and each series' largest
    excursion ``excursion_<series>_km``; empty for a run without them."""
    if "tide_amplitude" not in ds:
        return {}
    amp = ds["tide_amplitude"]
    out = {f"tide_{s}_{line}_km": float(amp.sel(series=s, line=line))
           for s in amp["series"].values for line in amp["line"].values}
    out.update({f"excursion_{s}_km": float(np.abs(ds[s].values).max()) for s in amp["series"].values})
    return out
