"""The periodogram of sepipe.analysis.metrics: the FFT grid scan against the direct normal equations.

dominant_period takes the argmin of the misfit over its frequency grid from FFTs on a uniform time grid
(_grid_misfits) and confirms it directly; the result must be the direct scan's, bit for bit.
"""
from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import minimize_scalar

from sepipe.analysis import metrics


def direct_dominant_period(t, x):
    """dominant_period with the direct scan of every grid frequency (the implementation before the FFT)."""
    t = np.asarray(t, float)
    x = np.asarray(x, float) - np.mean(x)
    span = t[-1] - t[0]
    w_lo, w_hi = 2 * np.pi / span, 2 * np.pi / (4.0 * (t[1] - t[0]))
    grid = np.arange(w_lo, w_hi, 2 * np.pi / span / 5.0)
    k = int(np.argmin(metrics._misfits(t, x, grid)))
    lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, grid.size - 1)]
    res = minimize_scalar(lambda w: metrics._misfits(t, x, np.array([w]))[0], bounds=(lo, hi), method="bounded",
                          options={"xatol": 1e-10})
    return float(2 * np.pi / res.x)


def signal(t, rng):
    """Two modes, a drift and noise: what a station displacement with higher-mode ripple looks like (km, h)."""
    return (3.0 * np.cos(2 * np.pi * t / 5.6 + 0.3) + 0.4 * np.sin(2 * np.pi * t / 1.3) + 0.01 * t
            + 0.05 * rng.standard_normal(t.size))


@pytest.mark.parametrize("t0, hours, step_min", [(0.0, 24.0, 2.0), (3.7, 197.0, 10.0), (0.0, 24.0, 5.0)])
def test_fft_grid_matches_direct_misfits(t0, hours, step_min):
    rng = np.random.default_rng(1)
    t = t0 + np.linspace(0.0, hours, int(round(hours * 60 / step_min)) + 1)
    x = signal(t, rng)
    x = x - x.mean()
    span = t[-1] - t[0]
    dw = 2 * np.pi / span / 5.0
    w_lo = 2 * np.pi / span
    grid = np.arange(w_lo, 2 * np.pi / (4.0 * (t[1] - t[0])), dw)
    fast = metrics._grid_misfits(t, x, w_lo, dw, grid.size)
    direct = metrics._misfits(t, x, grid)
    assert np.max(np.abs(fast - direct)) <= 1e-12 * float(x @ x)
    assert int(np.argmin(fast)) == int(np.argmin(direct))


@pytest.mark.parametrize("seed", range(5))
def test_dominant_period_is_the_direct_scans_bit_for_bit(seed):
    rng = np.random.default_rng(seed)
    t = np.linspace(0.0, 24.0, 721)
    x = signal(t, rng) * (1 + seed)
    assert metrics.dominant_period(t, x) == direct_dominant_period(t, x)
    assert metrics.dominant_period(t, x) == pytest.approx(5.6, rel=0.02)


def test_non_uniform_time_falls_back_to_the_direct_scan():
    rng = np.random.default_rng(7)
    t = np.sort(rng.uniform(0.0, 24.0, 500))
    t[0], t[-1] = 0.0, 24.0
    x = signal(t, rng)
    span = t[-1] - t[0]
    assert metrics._grid_misfits(t, x - x.mean(), 2 * np.pi / span, 2 * np.pi / span / 5.0, 100) is None
    assert metrics.dominant_period(t, x) == pytest.approx(5.6, rel=0.02)


def test_custom_longest_period_shifts_the_bins():
    """longest != window: w_lo is no multiple of dw; the FFT's phase factor takes it, same argmin as direct."""
    rng = np.random.default_rng(3)
    t = np.linspace(0.0, 24.0, 721)
    x = signal(t, rng)
    x = x - x.mean()
    w_lo, dw = 2 * np.pi / 17.3, 2 * np.pi / 24.0 / 5.0
    grid = np.arange(w_lo, 2 * np.pi / (4.0 * (t[1] - t[0])), dw)
    fast = metrics._grid_misfits(t, x, w_lo, dw, grid.size)
    assert np.max(np.abs(fast - metrics._misfits(t, x, grid))) <= 1e-12 * float(x @ x)
    assert metrics._grid_argmin(t, x, grid, w_lo, dw) == int(np.argmin(metrics._misfits(t, x, grid)))
