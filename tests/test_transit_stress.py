"""Quasi-static states of a transit (sepipe.physics.transit.stress.quasi_static): the states interpolated in
time between the profile's events against one exact Newton solve per sample.

The bound is 1e-6 m on every coordinate (the station's quasi-static displacement is one probe of them); the
per-sample solves themselves scatter by about 2e-7 m with their warm start (measured on every transit case of
the study: 2.4e-7 m at most), a millionth of the 1 m that would matter for the station's dynamic part.
"""
import numpy as np
import pytest

import sepipe
from sepipe.physics.discretization import assumed_modes
from sepipe.physics.transit import climbers
from sepipe.physics.discretization import fem
from sepipe.physics.transit import stress as transit_stress
from sepipe.physics.params import HOUR
from sepipe.physics.longitudinal.statics import solve_equilibrium
from sepipe.physics.transit.profile import Transit
from sepipe.pipeline.parameters import to_params

TOL_M = 1e-6


@pytest.fixture(scope="module")
def params():
    return to_params(sepipe.compose(["constants=thesis", "station.mass_t=200"])).with_(m_e=0.0)


def counted(monkeypatch):
    """Count the Newton solves quasi_static makes."""
    calls = []

    def solve(model, *a, **k):
        calls.append(1)
        return solve_equilibrium(model, *a, **k)

    monkeypatch.setattr(transit_stress, "solve_equilibrium", solve)
    return calls


def system_of(model, basis, trips, mass):
    return climbers.TransitSystem(model, climbers.rows_for(model, basis), trips, [mass] * len(trips))


def compare(system, duration_h, step_min, monkeypatch):
    t = np.linspace(0.0, duration_h * HOUR, int(round(duration_h * 60 / step_min)) + 1)
    pos = np.array([tr.position(t) for tr in system.transits])
    q0 = solve_equilibrium(system.model).q
    exact = transit_stress.quasi_static(system, pos, q0)
    calls = counted(monkeypatch)
    interp = transit_stress.quasi_static(system, pos, q0, t=t)
    station = system.model.probes["station"]
    return np.max(np.abs(interp - exact)), np.max(np.abs(station @ (interp - exact))), len(calls), t.size


def test_ground_to_station_as_in_the_study(params, monkeypatch):
    """transit_speed's trip (1 t, 200 km/h, Legendre N = 12, parked on the ground first) at 20 min output."""
    model = assumed_modes.build(params, 12, basis="legendre")
    trip = Transit(0.0, params.L01, 200 / 3.6, 600.0, depart_s=0.0)
    dq, ds, solves, samples = compare(system_of(model, "legendre", [trip], 1000.0), 204.0, 20.0, monkeypatch)
    assert dq < TOL_M and ds < TOL_M
    assert solves < samples / 2  # interpolated, not solved per sample (129 + a few of 613)


def test_two_climbers_crossing_the_station(params, monkeypatch):
    """Two 5 t climbers 1 h apart across the kink at the station (every event splits the interpolation)."""
    model = assumed_modes.build(params, 8, basis="legendre")
    trips = [Transit(params.L01 - 3e6, params.L01 + 1e6, 300 / 3.6, 600.0, depart_s=d) for d in (0.0, 3600.0)]
    dq, ds, solves, samples = compare(system_of(model, "legendre", trips, 5000.0), 16.0, 2.0, monkeypatch)
    assert dq < TOL_M and ds < TOL_M
    assert solves < samples


def test_fem_ribbon_is_solved_per_sample(params, monkeypatch):
    """FEM: an event at every node, no interval holds more samples than nodes: the per-sample solves exactly."""
    model = fem.build(params, 20)
    trip = Transit(params.L01 - 4e6, params.L01, 500 / 3.6, 600.0)
    t = np.linspace(0.0, 10 * HOUR, 61)
    pos = trip.position(t)[None, :]
    q0 = solve_equilibrium(model).q
    system = system_of(model, "sine", [trip], 1000.0)
    np.testing.assert_allclose(transit_stress.quasi_static(system, pos, q0, t=t),
                               transit_stress.quasi_static(system, pos, q0), rtol=0, atol=1e-9)


def test_times_must_be_the_profiles(params):
    model = assumed_modes.build(params, 4, basis="legendre")
    trip = Transit(0.0, 1e6, 200 / 3.6, 600.0)
    system = system_of(model, "legendre", [trip], 1000.0)
    t = np.linspace(0.0, 10 * HOUR, 11)
    with pytest.raises(ValueError, match="sample times"):
        transit_stress.quasi_static(system, trip.position(t)[None, :], np.zeros(model.n), t=t[::-1])
    with pytest.raises(ValueError, match="sample times"):
        transit_stress.quasi_static(system, trip.position(t)[None, :] + 1.0, np.zeros(model.n), t=t)


def test_barycentric_is_the_interpolating_polynomial():
    x = np.cos(np.pi * np.arange(9) / 8)
    f = np.vstack([x**3 - x, np.cos(x)])
    xs = np.array([-1.0, -0.3, 0.0, 0.77, 1.0, x[3]])
    got = transit_stress._barycentric(x, f, xs)
    np.testing.assert_allclose(got[0], xs**3 - xs, atol=1e-14)
    np.testing.assert_allclose(got[1], np.cos(xs), atol=1e-8)

