"""Issue 22, sunlight pressure (physics/solarpressure.py): the flat plate against hand numbers, the Earth's shadow
against the overlap of two discs written another way, the static deflection of a fixed Sun against the linear
stiffness, a run that stays in that equilibrium, the energy's change against the pressure's work, the keys'
one-line errors and the off case left as it was."""
import math

import numpy as np
import pytest

import sepipe
from sepipe.physics import forces, solarpressure, thirdbody
from sepipe.physics.discretization import assumed_modes
from sepipe.physics.longitudinal import integrate
from sepipe.physics.longitudinal.statics import solve_equilibrium
from sepipe.physics.planar.model import PlanarModel
from sepipe.pipeline.parameters import to_params

AU = solarpressure.AU
P0 = 1361.0 / 299792458.0  # N/m^2 at 1 AU (Kopp and Lean 2011 / c)


def _blocks(sun, Omega=0.0, rho_s=0.2, rho_d=0.3, face="along_track", r_earth=6378.0e3, rotating=False,
            duration_s=7200.0, dt=60.0):
    """The (tide, srp) blocks of a Sun standing still at ``sun`` (m): in the table's frame, or, with ``rotating``,
    in the frame turning at Omega (the table turns with it; a 60 s step makes its cubic interpolation exact to
    ~1e-12). Both GMs are 0: only the pressure reads the table."""
    t = -dt + dt * np.arange(int(duration_s / dt) + 4)
    sun = np.asarray(sun, dtype=float)
    if rotating:
        c, s = np.cos(Omega * t), np.sin(Omega * t)
        xyz = np.column_stack([c * sun[0] - s * sun[1], s * sun[0] + c * sun[1], np.full(t.size, sun[2])])
    else:
        xyz = np.tile(sun, (t.size, 1))
    table = np.hstack([np.tile([3.844e8, 0.0, 0.0], (t.size, 1)), xyz])
    return thirdbody.pack(0.0, 0.0, 0.0, -dt, dt, table), solarpressure.pack(rho_s, rho_d, face, r_earth)


def _fixed_sun(sun, **kw):
    """A field with only the pressure (and a non-rotating frame), its Sun fixed at ``sun``."""
    tide, srp = _blocks(sun, **kw)
    return forces.field(0.0, 3.986004418e14, tide=tide, srp=srp)


# --- the flat plate: Montenbruck and Gill eq. 3.75 by hand ---------------------------------------------------
# rho_s = 0.2, rho_d = 0.3, normal +y; e the unit vector to the Sun. F / (P A) = -cos [(1 - rho_s) e + 2 (rho_s cos
# + rho_d / 3) n], n flipped toward the Sun:
#   e = +y (face on):          -(0.8 + 2 (0.2 + 0.1)) y = -1.4 y
#   e = (sin 60, cos 60, 0):   -0.5 [0.8 (0.866025, 0.5, 0) + 2 (0.1 + 0.1) (0, 1, 0)] = (-0.346410, -0.4, 0)
#   e = -y (from behind):      n -> -y: +1.4 y
#   e = +x (edge on):          0
#   e = (0, 0.6, 0.8), face out_of_plane (n = z): cos = 0.8, -0.8 [0.8 (0, 0.6, 0.8) + 2 (0.16 + 0.1) (0, 0, 1)]
#                              = (0, -0.384, -0.928)
HAND = [
    ((0.0, 1.0, 0.0), "along_track", (0.0, -1.4, 0.0)),
    ((math.sin(math.pi / 3), 0.5, 0.0), "along_track", (-0.4 * math.sqrt(3) / 2, -0.4, 0.0)),
    ((0.0, -1.0, 0.0), "along_track", (0.0, 1.4, 0.0)),
    ((1.0, 0.0, 0.0), "along_track", (0.0, 0.0, 0.0)),
    ((0.0, 0.6, 0.8), "out_of_plane", (0.0, -0.384, -0.928)),
]


@pytest.mark.parametrize("e, face, want", HAND)
def test_flat_plate_against_hand_numbers(e, face, want):
    """The force per unit area of a plate 1 AU from the Sun, in full sunlight, to 1e-13 of P."""
    r = np.array([4.2164e7, 0.0, 0.0])
    fp = _fixed_sun(r + AU * np.asarray(e), face=face)
    got = np.array(forces.pressure3(*r, 0.0, fp))
    np.testing.assert_allclose(got / P0, want, rtol=0.0, atol=1e-13)
    assert forces.pressure_radial(r[0], 0.0, fp) == got[0]


def test_pressure_falls_with_the_square_of_the_distance():
    """(1 AU / d)^2: at 0.983 AU (early January) the pressure is 1 / 0.983^2 = 1.03489 times that at 1 AU (1e-12)."""
    r = np.array([4.2164e7, 0.0, 0.0])
    near = forces.pressure3(*r, 0.0, _fixed_sun(r + 0.983 * AU * np.array([0.0, 1.0, 0.0])))[1]
    far = forces.pressure3(*r, 0.0, _fixed_sun(r + AU * np.array([0.0, 1.0, 0.0])))[1]
    assert near / far == pytest.approx(1.0 / 0.983**2, rel=1e-12)


# --- the shadow: conical umbra and penumbra (Montenbruck and Gill, section 3.4.2) ----------------------------
def _lens_fraction(a, b, c):
    """Visible fraction of a disc of radius a whose centre is c from that of a disc of radius b (the overlap in
    the symmetric, Heron form of the lens area, not Montenbruck and Gill's)."""
    if c >= a + b:
        return 1.0
    k = 0.5 * math.sqrt((-c + a + b) * (c + a - b) * (c - a + b) * (c + a + b))
    lens = a * a * math.acos((c * c + a * a - b * b) / (2 * c * a)) + b * b * math.acos((c * c + b * b - a * a)
                                                                                        / (2 * c * b)) - k
    return 1.0 - lens / (math.pi * a * a)


RE, RS = 6378.0e3, solarpressure.R_SUN


def test_full_sun_and_umbra():
    """On the sunward side: 1; at GEO straight behind the Earth: 0 (the umbra reaches 1.38e6 km)."""
    sun = (AU, 0.0, 0.0)
    assert solarpressure.shadow(4.2164e7, 0.0, 0.0, *sun, RE, RS) == 1.0
    assert solarpressure.shadow(-4.2164e7, 0.0, 0.0, *sun, RE, RS) == 0.0
    assert solarpressure.shadow(-4.2164e7, 0.0, 3.0e6, *sun, RE, RS) == 0.0  # 3000 km north: still in the umbra
    assert solarpressure.shadow(-4.2164e7, 0.0, 8.0e6, *sun, RE, RS) == 1.0  # 8000 km north: in sunlight


def test_penumbra_point_by_hand():
    """GEO (42,164 km) behind the Earth, moved north to the point that sees the Earth's limb along the Sun-Earth line:
    a = asin(R_sun / d) = 0.2665 deg = 4.65e-3 rad, b = asin(R_E / r) = 8.70 deg; the parallax z / AU puts the Sun's
    centre h = c - b = -4.26e-5 rad inside the limb. By hand, with the limb taken straight across the small solar
    disk: visible = 1 - (acos(h / a) - (h / a) sqrt(1 - (h / a)^2)) / pi = 0.4942; the Earth's limb curves away from
    the Sun's disk, so a little more shows, less than a / b = 0.03 more. The lens area in Heron's form (another way of
    writing the overlap of two discs) gives the same to 1e-10 (both subtract terms of size b^2 = 340 times the solar
    disc's area, with acos near 1 in the Earth's term: measured 1.2e-12)."""
    r_geo = 4.2164e7
    b = math.asin(RE / r_geo)
    x, z = -r_geo * math.cos(b), r_geo * math.sin(b)
    sun = np.array([AU, 0.0, 0.0])
    d = np.array([AU - x, 0.0, -z])
    a = math.asin(RS / np.linalg.norm(d))
    c = math.acos(-(np.array([x, 0.0, z]) @ d) / (r_geo * np.linalg.norm(d)))
    assert a == pytest.approx(math.radians(0.2665), rel=2e-3) and b == pytest.approx(math.radians(8.697), rel=1e-3)
    h = (c - b) / a
    flat = 1.0 - (math.acos(h) - h * math.sqrt(1.0 - h * h)) / math.pi
    assert flat == pytest.approx(0.4942, abs=2e-4)
    nu = solarpressure.shadow(x, 0.0, z, *sun, RE, RS)
    assert flat < nu < flat + a / b
    assert nu == pytest.approx(_lens_fraction(a, b, c), abs=1e-10)


def test_shadow_is_continuous_across_the_penumbra():
    """Along a line crossing the shadow's edge at GEO the fraction runs monotonically from 0 to 1, in steps of at
    most 0.01 per 2 km (the penumbra is ~ 2 a r = 390 km wide there)."""
    sun = (AU, 0.0, 0.0)
    zs = np.linspace(6.10e6, 6.70e6, 301)
    nu = np.array([solarpressure.shadow(-4.2164e7, 0.0, z, *sun, RE, RS) for z in zs])
    assert nu[0] == 0.0 and nu[-1] == 1.0
    assert np.all(np.diff(nu) >= 0.0) and np.max(np.diff(nu)) < 0.01
    mid = (nu > 0) & (nu < 1)
    assert mid.sum() > 100


# --- statics and dynamics under a fixed Sun ---------------------------------------------------------------
def _earth(extra=()):
    return to_params(sepipe.compose(["constants=earth", "environment.solar_pressure=true", *extra]))


def _fixed_sun_params(p, direction, duration_s):
    """``p`` with its pressure's Sun fixed in the rotating frame at 1 AU along ``direction`` (rho_s = 0,
    rho_d = 0.1, face along-track), no shadow."""
    e = np.asarray(direction, dtype=float) / np.linalg.norm(direction)
    tide, srp = _blocks(AU * e, Omega=p.Omega, rho_s=0.0, rho_d=0.1, r_earth=p.R, rotating=True,
                        duration_s=duration_s)
    return p.with_(tide=tide, srp=srp)


def test_static_deflection_is_the_linear_stiffness_answer():
    """Earth preset, assumed modes (legendre_log N = 8), the Sun fixed at 45 deg between the radial and the
    along-track direction (3 h before local noon), face along-track, rho_d = 0.1: the radial push is
    -P cos45 e_x = -P / 2 per unit area. The nonlinear static deflection (Newton on Q(q) = 0 with and without the
    pressure) equals H^-1 J^T (wa P) to 2e-5: the deflection is ~1 km, and the quadratic term of the field is of
    relative size deflection / r_station = 2.7e-5 (measured 3.7e-6 at the station);
    the station and the counterweight move earthward by the numbers printed (docs/architecture.md)."""
    p = _fixed_sun_params(_earth(), (1.0, 1.0, 0.0), 86400.0)
    on = assumed_modes.build(p, 8, basis="legendre_log")
    off = assumed_modes.build(p.with_(srp=None, tide=None), 8, basis="legendre_log")
    q_off, q_on = solve_equilibrium(off).q, solve_equilibrium(on).q
    load = on.J.T @ (on.wa * forces.pressure_radial_v(on.radii(q_off), 0.0, on.field))
    lin = np.linalg.solve(off.stiffness(q_off), load)
    for probe in ("station", "counterweight"):
        nonlinear = on.probes[probe] @ (q_on - q_off)
        linear = on.probes[probe] @ lin
        print(f"static deflection, {probe}: {nonlinear:.6f} m (linear {linear:.6f} m)")
        assert nonlinear < -1.0  # earthward, metres
        assert nonlinear == pytest.approx(linear, rel=2e-5)


@pytest.mark.parametrize("backend", ["cyrk", "scipy"])
def test_run_started_in_the_sunlit_equilibrium_stays_there(backend):
    """With the Sun fixed in the rotating frame the pressure is a constant load: a run started in the static
    equilibrium with it stays within 1 mm of it over 12 h on both longitudinal paths (while the equilibrium is
    metres away from the unlit one), so the dynamics and the statics see the same force."""
    p = _fixed_sun_params(_earth(), (1.0, 1.0, 0.0), 13 * 3600.0)
    on = assumed_modes.build(p, 8, basis="legendre_log")
    off = assumed_modes.build(p.with_(srp=None, tide=None), 8, basis="legendre_log")
    q_on, q_off = solve_equilibrium(on).q, solve_equilibrium(off).q
    tr = integrate.integrate(on, q_on, np.zeros(on.n), 12 * 3600.0, 25, rtol=1e-11, atol_m=1e-7, backend=backend)
    for probe in ("station", "counterweight"):
        drift = np.max(np.abs(on.probes[probe] @ (tr.q - q_on[:, None])))
        assert drift < 1e-3, (probe, drift)
        assert abs(on.probes[probe] @ (q_on - q_off)) > 1.0


# --- the energy: not conservative, so E(t) - E(0) = the pressure's work ----------------------------------
def test_energy_change_is_the_pressures_work_radial():
    """Earth preset with the real Sun (DE421, 2030-03-20, the equinox: the lower ribbon passes through the shadow
    each day), 24 h from the unlit equilibrium at rest, scipy DOP853 at rtol 1e-11 with the work W' = sum wa P rdot
    integrated beside the state: E(t) - E(0) = W(t) to 1e-6 of max |W| (measured ~1e-9)."""
    from scipy.integrate import solve_ivp

    p = _earth(["environment.epoch=2030-03-20T00:00:00", "sim.duration_h=25"])
    on = assumed_modes.build(p, 6, basis="legendre_log")
    off = assumed_modes.build(p.with_(srp=None, tide=None), 6, basis="legendre_log")
    q0, n = solve_equilibrium(off).q, on.n
    rhs = integrate.make_rhs(on)

    def aug(t, y):
        return np.append(rhs(t, y[:-1]), on.surface_power(y[:n], y[n:2 * n], t))

    ts = np.linspace(0.0, 86400.0, 97)
    sol = solve_ivp(aug, (0.0, ts[-1]), np.concatenate([q0, np.zeros(n), [0.0]]), method="DOP853", t_eval=ts,
                    rtol=1e-11, atol=1e-9)
    assert sol.status == 0
    E = np.array([on.energy(sol.y[:n, i], sol.y[n:2 * n, i]) for i in range(ts.size)])
    W = sol.y[-1]
    print(f"max |W| = {np.max(np.abs(W)):.6e} J, max |dE - W| = {np.max(np.abs(E - E[0] - W)):.3e} J")
    assert np.max(np.abs(W)) > 1.0
    assert np.max(np.abs(E - E[0] - W)) <= 1e-6 * np.max(np.abs(W))


def test_energy_change_is_the_pressures_work_planar():
    """The same for the planar ribbon with the out-of-plane field (the pressure's along-track and north parts do
    work too; the Coriolis force none): the Jacobi integral's change equals sum wa P . v integrated, 1e-6 of max |W|
    over 12 h."""
    from scipy.integrate import solve_ivp

    p = _earth(["environment.epoch=2030-06-21T00:00:00", "sim.duration_h=13", "environment.srp_specular=0.3"])
    base = assumed_modes.build(p, 5, basis="legendre_log")
    pm = PlanarModel(base, out_of_plane=True)
    off = assumed_modes.build(p.with_(srp=None, tide=None), 5, basis="legendre_log")
    q0, n = pm.embed(solve_equilibrium(off).q), pm.n

    def aug(t, y):
        q, v = y[:n], y[n:2 * n]
        power = np.sum(base.wa * forces.pressure3_v(np.ascontiguousarray(pm.positions(q)), t, p.field) * pm.velocities(v))
        return np.append(pm.rhs(t, y[:-1]), power)

    ts = np.linspace(0.0, 12 * 3600.0, 49)
    sol = solve_ivp(aug, (0.0, ts[-1]), np.concatenate([q0, np.zeros(n), [0.0]]), method="DOP853", t_eval=ts,
                    rtol=1e-11, atol=1e-9)
    assert sol.status == 0
    E = np.array([pm.energy(sol.y[:n, i], sol.y[n:2 * n, i]) for i in range(ts.size)])
    W = sol.y[-1]
    print(f"planar: max |W| = {np.max(np.abs(W)):.6e} J, max |dE - W| = {np.max(np.abs(E - E[0] - W)):.3e} J")
    assert np.max(np.abs(W)) > 1.0
    assert np.max(np.abs(E - E[0] - W)) <= 1e-6 * np.max(np.abs(W))


# --- keys ----------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("overrides, key", [
    (["ribbon.width_m=0"], "ribbon.width_m"),
    (["ribbon.width_m=-1"], "ribbon.width_m"),
    (["environment.srp_specular=1.2"], "environment.srp_specular"),
    (["environment.srp_diffuse=-0.1"], "environment.srp_diffuse"),
    (["environment.srp_specular=0.6", "environment.srp_diffuse=0.6"], "environment.srp_diffuse"),
    (["environment.srp_specular=1", "environment.srp_diffuse=0"], "environment.srp_specular"),
    (["environment.srp_specular=1", "environment.srp_diffuse=0", "model.dynamics=planar",
      "environment.srp_face=out_of_plane"], "environment.srp_face"),
    (["environment.epoch=2060-01-01T00:00:00"], "environment.epoch"),
])
def test_bad_solar_pressure_keys_name_the_key(overrides, key):
    with pytest.raises(ValueError, match=key) as err:
        sepipe.compose(["environment.solar_pressure=true", *overrides])
    assert "\n" not in str(err.value)


def test_accepted_combinations():
    """A mirror on the planar model with the out-of-plane field, and the out-of-plane face on a radial model (it
    takes the radial part (1 - rho_s) e_x), are accepted."""
    sepipe.compose(["environment.solar_pressure=true", "environment.srp_specular=1", "environment.srp_diffuse=0",
                    "model.dynamics=planar", "model.out_of_plane=true", "environment.srp_face=out_of_plane"])
    sepipe.compose(["environment.solar_pressure=true", "environment.srp_face=out_of_plane"])


def test_off_leaves_the_field_and_the_models_as_they_were():
    """Off (the default): no pressure slot, no table; the keys of the face are recorded as ignored when set."""
    p = to_params(sepipe.compose([]))
    assert p.field[forces.SRP] == 0.0 and p.field.size == len(forces.LAYOUT)
    cfg = sepipe.compose(["ribbon.width_m=2"])
    assert any(s.startswith("ribbon.width_m=2") for s in cfg.ignored)


def test_sun_table_present_without_the_suns_tide():
    """solar_pressure alone packs the Sun's table with both GMs 0: the tide slot stays 0 (no tide computed), the
    pressure's table slot points at the table, and the Sun it reads is DE421's, within 2% of 1 AU."""
    p = _earth()
    fp = p.field
    assert fp[forces.TIDE] == 0.0 and fp[forces.SRP] != 0.0
    b = int(fp[forces.SRP])
    tb = int(fp[b + solarpressure.TABLE])
    assert fp[tb + thirdbody.GMS] == 0.0 and fp[tb + thirdbody.GMM] == 0.0
    d = np.linalg.norm(solarpressure.sun_position(3600.0, fp, b)) / AU
    assert 0.98 < d < 1.02


# --- run outputs ---------------------------------------------------------------------------------------------
def test_run_carries_the_pressure_per_unit_mass_at_the_station_and_counterweight():
    """A 6 h run of the earth preset with the pressure: the environment's acceleration at the station is the
    pressure per unit mass there, width P / (gamma A(L01)), P from the force core at the station's reference
    position (1e-15 relative: the same arithmetic); at 2030-01-01T06 UTC, longitude 0, the Sun is near +y, so the
    along-track part is about -P c (c + 2 rho_d / 3) w / (gamma A), c = cos(dec), ~ -3.3e-4 m/s^2 at the station
    (A = A_m = 10 mm^2 there); checked to 2% (the Sun is not exactly at +y: the equation of time, the Earth's
    distance 0.9833 AU rounded)."""
    from sepipe.physics import design

    cfg = sepipe.compose(["constants=earth", "environment.solar_pressure=true", "sim.duration_h=6",
                          "model.n_modes=4"])
    ds = sepipe.simulate(cfg)
    p = to_params(cfg)
    a = ds["station_environment_accel"].values
    assert np.array_equal(a, ds["station_pressure_accel"].values)  # no other environment force on
    t_s = ds["time"].values * 3600.0
    want = p.width / design.linear_density(p, p.L01) * np.array(forces.pressure3(p.station_radius, 0.0, 0.0,
                                                                                 t_s[-1], p.field))
    np.testing.assert_allclose(a[-1], want, rtol=1e-15)
    dec = math.asin(0.384)  # the Sun's declination on 1 January, -23.0 deg
    c = math.cos(dec)
    hand = -P0 / 0.9833**2 * c * (c + 0.2 / 3) * p.width / (p.gamma * p.A_m)
    print(f"station along-track pressure accel {a[-1, 1]:.6e} m/s^2, hand {hand:.6e}")
    assert a[-1, 1] == pytest.approx(hand, rel=0.02)
    assert ds["station_environment_accel"].attrs["applied"] == "radial"
    assert "tide_amplitude" not in ds  # no tide on: no tidal lines fitted


# tests/independent/srp_static_exact.log (cubic FEM 384 + 384 elements, converged to 3e-12; shooting and
# Richardson-extrapolated linear elements agree to 3e-11): the linear static deflection (m) under the same Sun
INDEPENDENT_STATION_M, INDEPENDENT_COUNTERWEIGHT_M = -1122.754518882, -1678.033657211


@pytest.mark.parametrize("n_modes", [8, 12])
def test_static_deflection_matches_the_independent_solver(n_modes):
    """The linear static deflection under the Sun fixed 45 deg from the radial direction (exact geometry: each
    element's own distance and direction to the Sun) against a solver written without access to this code
    (tests/independent/srp_static_exact.py), at two resolutions: within 1e-8 (measured 2.8e-9 at N = 8, 3.8e-10
    at N = 12)."""
    p = _fixed_sun_params(_earth(), (1.0, 1.0, 0.0), 86400.0)
    on = assumed_modes.build(p, n_modes, basis="legendre_log")
    off = assumed_modes.build(p.with_(srp=None, tide=None), n_modes, basis="legendre_log")
    q_off = solve_equilibrium(off).q
    load = on.J.T @ (on.wa * forces.pressure_radial_v(on.radii(q_off), 0.0, on.field))
    lin = np.linalg.solve(off.stiffness(q_off), load)
    assert on.probes["station"] @ lin == pytest.approx(INDEPENDENT_STATION_M, rel=1e-8)
    assert on.probes["counterweight"] @ lin == pytest.approx(INDEPENDENT_COUNTERWEIGHT_M, rel=1e-8)
