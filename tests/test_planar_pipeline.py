"""``model.dynamics=planar`` through the public API: modes, runs (free and with a climber), validation."""
from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

import sepipe
from sepipe.physics.planar.model import PlanarModel
from sepipe.physics.planar.solve import integrate_free
from sepipe.physics.longitudinal.statics import solve_equilibrium
from sepipe.pipeline.api import build_model
from sepipe.pipeline.parameters import to_params

BASE = ["constants=consistent", "model.dynamics=planar", "model.basis=legendre_log", "model.n_modes=4"]


def test_modes_longest_first_with_labels():
    ds = sepipe.modes(sepipe.compose(BASE + ["model.n_linear_modes=4"]))
    assert np.all(np.diff(ds.period.values) <= 0)
    labels = list(ds.mode_label.values)
    assert list(ds.label.values) == labels  # the coordinate, for ds.period.to_series() and selection
    assert labels[0] == "pendulum" and labels[1] == "out_of_plane_pendulum"
    assert set(labels) <= {"pendulum", "lateral", "longitudinal", "out_of_plane_pendulum", "out_of_plane"}
    assert ds.period.values[0] == pytest.approx(170.7, rel=2e-3)  # the independent solver: 170.700 h
    np.testing.assert_allclose(ds.kinetic_fraction.sum("component"), 1.0, atol=1e-12)
    assert float(np.abs(ds.mode_shape_along_track_upper.isel(mode=0)).max()) == pytest.approx(1.0)


def test_free_run_dataset(tmp_path):
    """A free run with the station pushed 50 km east: the Jacobi integral holds, the angular-momentum change is
    the anchor's torque integrated, and the libration swings with the pendulum period."""
    cfg = sepipe.compose(BASE + ["sim.initial=equilibrium", "sim.initial_along_track_km=50", "sim.duration_h=12",
                                 "sim.output_step_min=10"])
    ds = sepipe.simulate(cfg)
    assert ds.attrs["dynamics"] == "planar"
    assert ds.station_along_track.values[0] == pytest.approx(50.0)
    assert ds.attrs["energy_balance_relative"] < 1e-6
    assert ds.attrs["angular_momentum_balance_relative"] < 1e-3  # trapezoidal rule on a 10 min grid: 1.8e-4
    lib0 = float(ds.libration_station[0])
    assert lib0 == pytest.approx(np.degrees(np.arctan2(50.0, 35863.1)), rel=1e-4)  # R_G - R = 35863.1 km
    # 12 h is 7 % of the 170.7 h pendulum period: cos(2 pi 12 / 170.7) = 0.905 of the start, give or take the
    # faster lateral modes the static-load shape also excites
    assert 0.8 < float(ds.libration_station[-1]) / lib0 < 1.0
    path = tmp_path / "planar.nc"
    ds.to_netcdf(path)
    back = xr.open_dataset(path)
    assert "mode_label" in back and back.q.sizes["coord"] == 2 * 8
    back.close()


def test_free_run_compiled_equals_python():
    cfg = sepipe.compose(BASE)
    m = build_model(cfg)
    pm = PlanarModel(m, out_of_plane=True)
    q0 = pm.embed(solve_equilibrium(m).q) + np.random.default_rng(2).normal(size=pm.n) * 1e3
    a = integrate_free(pm, q0, np.zeros(pm.n), 6 * 3600.0, 7, rtol=1e-10, atol_m=1e-5, backend="scipy")
    b = integrate_free(pm, q0, np.zeros(pm.n), 6 * 3600.0, 7, rtol=1e-10, atol_m=1e-5, backend="cyrk")
    assert np.max(np.abs(a.q - b.q)) < 1e-3  # m; measured 3e-7 m over 24 h


def test_transit_run_budgets():
    """2 t from the ground to 3000 km at 500 km/h: E - E0 = drive work, dH = integrated anchor torque, and the
    climber's angular momentum grows by about m Omega (r1^2 - r0^2). The Legendre family contains y = S, so the
    torque identity (P5) is exact; legendre_log misses it by 4.6e-3 at N = 4 and 1.3e-8 at N = 8."""
    cfg = sepipe.compose(BASE + ["model.basis=legendre", "sim.initial=equilibrium", "climber.motion=transit", "climber.mass_kg=2000",
                                 "climber.start_km=0", "climber.end_km=3000", "climber.speed_km_h=500",
                                 "sim.after_arrival_h=2", "sim.output_step_min=5"])
    ds = sepipe.simulate(cfg)
    assert ds.attrs["energy_balance_relative"] < 1e-8
    assert ds.attrs["angular_momentum_balance_relative"] < 1e-3  # trapezoidal rule on the 5 min grid
    p = to_params(cfg)
    r = ds.climber_radius.isel(climber=0).values * 1e3
    Hc = ds.climber_angular_momentum.isel(climber=0).values
    # measured: 7.1451e12 against 7.1451e12 (with the reference radii R and R + (1 + eps0) 3000 km: 7.1629e12,
    # 0.25 % more: the climber's weight lowers the ribbon under it)
    assert Hc[-1] - Hc[0] == pytest.approx(2000.0 * p.Omega * (r[-1]**2 - r[0]**2), rel=1e-4)
    assert float(ds.station_along_track.min()) < 0.0  # the Coriolis force of the climb pushes west


@pytest.mark.parametrize("overrides, key", [
    (["control.actuator=anchor"], "control.actuator"),
    (["climber.motion=transit", "climber.mass_kg=100", "model.method=fem", "model.n_elements=10",
      "sim.after_arrival_h=1"], "model.method"),
    (["sim.initial_out_of_plane_km=5"], "sim.initial_out_of_plane_km"),
    (["sim.initial_along_track_km=1e5"], "sim.initial_along_track_km"),
    (["sim.solver=RK45"], "sim.solver"),
])
def test_bad_planar_input(overrides, key):
    with pytest.raises(ValueError, match=key.replace(".", r"\.")):
        sepipe.simulate(sepipe.compose(BASE + overrides))


@pytest.mark.parametrize("overrides, key", [
    (["model.out_of_plane=true"], "model.out_of_plane"),
    (["sim.initial_along_track_km=5"], "sim.initial_along_track_km"),
])
def test_planar_keys_need_planar(overrides, key):
    with pytest.raises(ValueError, match=key.replace(".", r"\.")):
        sepipe.simulate(sepipe.compose(["constants=consistent", *overrides]))


def test_heavy_climber_is_refused():
    """20 t at the ground weighs more than the 61.6 kN tension there: the ribbon below it would be in
    compression, without lateral stiffness."""
    cfg = sepipe.compose(BASE + ["climber.motion=transit", "climber.mass_kg=20000", "climber.start_km=0",
                                 "climber.end_km=3000", "climber.speed_km_h=500", "sim.after_arrival_h=1"])
    with pytest.raises(ValueError, match=r"climber\.mass_kg.*compression"):
        sepipe.simulate(cfg)


def test_out_of_plane_swing():
    """The station pushed 20 km north swings back with the 23.7 h out-of-plane pendulum: after a quarter
    period (5.93 h) it is near the plane; the in-plane fields move only at second order (no linear coupling)."""
    cfg = sepipe.compose(BASE + ["model.out_of_plane=true", "sim.initial=equilibrium",
                                 "sim.initial_out_of_plane_km=20", "sim.duration_h=12", "sim.output_step_min=10"])
    ds = sepipe.simulate(cfg)
    z = ds.station_out_of_plane.values
    assert z[0] == pytest.approx(20.0)
    quarter = ds.attrs["out_of_plane_pendulum_period_h"] / 4
    i = int(np.argmin(np.abs(ds.time.values - quarter)))
    assert abs(z[i]) < 0.35 * z[0]  # the static-load shape also holds faster out-of-plane modes
    # second order in z only: z0^2 / (X_s - R) = 11 m of radial motion, whose Coriolis force moves the station
    # along-track by 8 m in 12 h (measured)
    assert np.max(np.abs(ds.station_along_track.values)) < 0.05
    assert ds.attrs["energy_balance_relative"] < 1e-6
