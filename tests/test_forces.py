"""The force core (sepipe.physics.forces) and its worked example, Earth's J2 term, end to end.

Reference numbers of the J2 case come from an independent solver written without access to this code
(Chebyshev collocation and shooting of the continuum, tests/independent/j2_continuum.py; its converged
values below, agreeing between the two methods to 1e-8 m and 1e-10 h).
"""
from __future__ import annotations

import numpy as np
import pytest

import sepipe
from sepipe.physics import forces
from sepipe.physics.params import HOUR
from sepipe.physics.longitudinal.statics import solve_equilibrium
from sepipe.pipeline.api import build_model

MU, OMEGA = 3.9860044e14, 2.0 * np.pi / 86400.0
FIELDS = {"spherical": forces.field(OMEGA, MU), "j2": forces.field(OMEGA, MU, forces.J2_EARTH)}

# Independent continuum solver, consistent preset, station 200 t (tests/independent/j2_continuum.py)
IND_STATION_M, IND_COUNTERWEIGHT_M = -233.651168, -243.224698
IND_PERIODS_H = {"spherical": (5.7584397737, 2.1222510663, 1.0241640740),
                 "j2": (5.7584956172, 2.1222604644, 1.0241659489)}
IND_GEO_SHIFT_M = 521.296812


def _points(n=20, seed=1):
    rng = np.random.default_rng(seed)
    r = rng.uniform(6.5e6, 1.4e8, n)
    lat, lon = rng.uniform(-0.6, 0.6, n), rng.uniform(-np.pi, np.pi, n)
    return np.array([r * np.cos(lat) * np.cos(lon), r * np.cos(lat) * np.sin(lon), r * np.sin(lat)])


def _u3(x, y, z, fp):
    """Absolute potential from the change relative to a point on the x axis plus the axis potential."""
    x0 = 4.0e7
    return forces.potential(x0, 0.0, fp) + forces.potential3_change(x0, x - x0, y, z, 0.0, fp)


@pytest.mark.parametrize("name", FIELDS)
def test_accel3_is_minus_the_gradient_of_the_potential(name):
    fp = FIELDS[name]
    pos = _points()
    acc = forces.accel3_v(np.ascontiguousarray(pos), 0.0, fp)
    h = 1.0  # m; central differences of a potential of size mu / r ~ 1e7 J/kg: error ~ 1e-9 relative
    for k in range(3):
        e = np.zeros(3)
        e[k] = h
        plus = np.array([_u3(*(p + e), fp) for p in pos.T])
        minus = np.array([_u3(*(p - e), fp) for p in pos.T])
        np.testing.assert_allclose(acc[k], -(plus - minus) / (2 * h), rtol=0, atol=2e-7 * np.abs(acc).max())


@pytest.mark.parametrize("name", FIELDS)
def test_radial_forms_are_the_3d_field_on_the_equatorial_axis(name):
    fp = FIELDS[name]
    r = np.geomspace(6.4e6, 1.5e8, 40)
    f = forces.radial_v(r, 0.0, fp)
    ax = np.array([forces.accel3(x, 0.0, 0.0, 0.0, fp)[0] for x in r])
    np.testing.assert_allclose(ax, f, rtol=1e-14, atol=1e-18)
    dr = 1e-3 * r
    np.testing.assert_allclose(forces.radial_gradient_v(r, 0.0, fp),
                               (forces.radial_v(r + dr, 0.0, fp) - forces.radial_v(r - dr, 0.0, fp)) / (2 * dr),
                               rtol=1e-5)
    # U changes by -integral f dr, and the slope form equals the plain difference where that is accurate
    r_ref = 0.9 * r
    slope = forces.potential_slope_v(r_ref, r, 0.0, fp)
    plain = (forces.potential_v(r, 0.0, fp) - forces.potential_v(r_ref, 0.0, fp)) / (r - r_ref)
    np.testing.assert_allclose(slope, plain, rtol=1e-10)
    f_mid = forces.radial_v(np.sqrt(r * r_ref), 0.0, fp)
    assert np.all(np.sign(slope) == -np.sign(f_mid)) or name == "j2"  # f changes sign only at GEO
    yy, zz = forces.lateral_gradients_v(r, 0.0, fp)
    ay = np.array([forces.accel3(x, 1.0, 0.0, 0.0, fp)[1] for x in r])
    az = np.array([forces.accel3(x, 0.0, 1.0, 0.0, fp)[2] for x in r])
    np.testing.assert_allclose(yy, ay, rtol=1e-9, atol=1e-22)
    np.testing.assert_allclose(zz, az, rtol=1e-9, atol=1e-22)


def test_j2_is_off_unless_asked_and_leaves_the_spherical_field_bit_for_bit():
    r = np.geomspace(6.4e6, 1.5e8, 50)
    plain = forces.field(OMEGA, MU, 0.0)
    assert plain[forces.K_J2] == 0.0
    np.testing.assert_array_equal(forces.radial_v(r, 0.0, plain), OMEGA**2 * r - MU / r**2)
    assert sepipe.compose([]).environment.j2 is False


def test_j2_synchronous_radius_closed_form():
    """The root of f(r) = 0 moves out by k / (3 mu r_G^2) r_G to first order in J2 (k = 3/2 J2 mu Re^2)."""
    fp = FIELDS["j2"]
    rg = (MU / OMEGA**2) ** (1.0 / 3.0)
    shift = forces.j2_geo_radius(fp) - rg
    first_order = fp[forces.K_J2] / (3.0 * MU * rg**2) * rg
    assert shift == pytest.approx(first_order, rel=1e-4)  # second order: J2 (Re/r_G)^2 ~ 2.5e-5
    assert shift == pytest.approx(IND_GEO_SHIFT_M, abs=1e-3)  # the independent solver's root (mu, Omega equal)


def _equilibrium(overrides):
    cfg = sepipe.compose(["constants=consistent", *overrides])
    model = build_model(cfg)
    q = solve_equilibrium(model).q
    return cfg, model, q


# assumed modes at two resolutions and FEM at two meshes: the convergence of the J2 response (m, s)
RESOLUTIONS = {"legendre_log N=8": (["model.basis=legendre_log", "model.n_modes=8"], 1e-3, 1e-4),
               "legendre_log N=12": (["model.basis=legendre_log", "model.n_modes=12"], 1e-3, 1e-4),
               "fem 400": (["model.method=fem", "model.n_elements=400"], 0.3, 3e-3),
               "fem 1600": (["model.method=fem", "model.n_elements=1600"], 0.03, 3e-4)}


@pytest.mark.parametrize("label", RESOLUTIONS)
def test_j2_equilibrium_matches_the_independent_solver(label):
    overrides, tol_m, _ = RESOLUTIONS[label]
    _, model, q = _equilibrium(["environment.j2=true", *overrides])
    assert model.probes["station"] @ q == pytest.approx(IND_STATION_M, abs=tol_m)
    assert model.probes["counterweight"] @ q == pytest.approx(IND_COUNTERWEIGHT_M, abs=tol_m)
    _, model0, q0 = _equilibrium(overrides)
    assert np.max(np.abs(q0)) < 1e-6  # the design is the spherical Earth's equilibrium


@pytest.mark.parametrize("label", RESOLUTIONS)
def test_j2_lengthens_the_periods_as_the_independent_solver_says(label):
    overrides, _, tol_s = RESOLUTIONS[label]
    periods = {}
    for name, extra in (("spherical", []), ("j2", ["environment.j2=true"])):
        ds = sepipe.modes(sepipe.compose(["constants=consistent", *extra, *overrides]))
        periods[name] = ds.period.values[:3]
        np.testing.assert_allclose(periods[name], IND_PERIODS_H[name], rtol=2e-4 if "fem 400" in label else 2e-6)
    shift_s = (periods["j2"] - periods["spherical"]) * HOUR
    ind_shift_s = (np.array(IND_PERIODS_H["j2"]) - np.array(IND_PERIODS_H["spherical"])) * HOUR
    # the J2 shifts (0.20, 0.034, 0.0067 s): within 1e-6 s (assumed modes) of the independent ones, 2e-5 s at FEM 400
    assert np.max(np.abs(shift_s - ind_shift_s)) < tol_s * 1e-2


# every system and path: started in the J2 equilibrium (found by the Python statics), a path that missed the
# J2 force would swing by about 0.23 km; one that sees it stays within integration error
PATHS = {
    "free, compiled": ["model.basis=legendre_log", "model.n_modes=8"],
    "free, scipy": ["model.basis=legendre_log", "model.n_modes=8", "sim.backend=scipy"],
    "free, fem": ["model.method=fem", "model.n_elements=100"],
    "planar 3D, compiled": ["model.dynamics=planar", "model.basis=legendre_log", "model.n_modes=6",
                            "model.out_of_plane=true"],
    "anchor control, compiled": ["control.actuator=anchor", "model.basis=legendre_log", "model.n_modes=8"],
    "counterweight control, compiled": ["control.actuator=counterweight", "model.basis=legendre_log",
                                        "model.n_modes=8"],
}


@pytest.mark.parametrize("label", PATHS)
def test_every_path_holds_the_j2_equilibrium(label):
    cfg = sepipe.compose(["constants=consistent", "environment.j2=true", "sim.initial=equilibrium",
                          "sim.duration_h=6", *PATHS[label]])
    s = sepipe.simulate(cfg).station_displacement.values  # km
    assert s[0] == pytest.approx(IND_STATION_M / 1e3, abs=3e-4 if "fem" in label else 2e-6)
    assert np.ptp(s) < 1e-7  # km: 0.1 mm, against 233 m without the J2 force


def test_a_transit_sees_j2_on_the_compiled_and_the_python_path():
    """A climber's run with J2 on both transit paths agrees, and differs from the run without J2 by the static
    shift (0.23 km at the station) plus J2's share of the climber's weight along its path (at most 1.6e-3, at the
    ground) of the response, so neither path dropped the force."""
    base = ["constants=consistent", "case=transit_speed", "climber.mass_kg=1000", "climber.speed_km_h=500",
            "model.basis=legendre_log", "model.n_modes=6", "sim.after_arrival_h=1", "sim.initial=equilibrium"]
    runs = {(j2, b): sepipe.simulate(sepipe.compose(base + [f"environment.j2={j2}", f"sim.backend={b}"]))
            for j2 in ("true", "false") for b in ("cyrk", "scipy")}
    s = {k: v.station_displacement.values for k, v in runs.items()}
    np.testing.assert_allclose(s[("true", "cyrk")], s[("true", "scipy")], rtol=0, atol=1e-6)
    shift = s[("true", "cyrk")] - s[("false", "cyrk")]
    assert shift[0] == pytest.approx(IND_STATION_M / 1e3, abs=2e-6)
    assert 1e-4 * np.ptp(s[("false", "cyrk")]) < np.ptp(shift) < 2e-3 * np.ptp(s[("false", "cyrk")])
