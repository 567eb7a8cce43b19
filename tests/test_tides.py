"""Issue 22, item 4: the Moon's and the Sun's tides (physics/thirdbody.py, pipeline/ephemeris.py): the tidal
acceleration against its closed form on the Earth-Moon line, its potential against the acceleration, the
interpolated ephemeris against skyfield's, the field off bit for bit, and the keys' errors."""
import math
from decimal import Decimal, getcontext

import numpy as np
import pytest

import sepipe
from sepipe.physics import forces, thirdbody
from sepipe.pipeline import ephemeris
from sepipe.pipeline.parameters import to_params

MU = 3.986004418e14
D_MOON = 3.844e8


def _fixed(moon=(D_MOON, 0.0, 0.0), sun=(0.0, 1.496e11, 0.0), gm_moon=thirdbody.GM_MOON, gm_sun=0.0,
           Omega=0.0):
    """A field whose bodies stand still in the table's frame (a constant table)."""
    tab = np.tile([*moon, *sun], (6, 1)).astype(float)
    return forces.field(Omega, MU, tide=thirdbody.pack(gm_moon, gm_sun, 0.0, -3600.0, 3600.0, tab))


@pytest.mark.parametrize("x", [6.4e6, 4.2164e7, 1.0e8, -1.0e8, 3.0e8])
def test_tide_on_the_earth_moon_line_is_the_closed_form(x):
    """On the line through the Moon: a = GM (1 / (D - x)^2 - 1 / D^2) toward the Moon, to 1e-13."""
    fp = _fixed()
    ax, ay, az = thirdbody.accel(x, 0.0, 0.0, 0.0, fp, int(fp[forces.TIDE]))
    exact = thirdbody.GM_MOON * (1.0 / (D_MOON - x) ** 2 - 1.0 / D_MOON**2)
    assert ax == pytest.approx(exact, rel=1e-13)
    assert ay == 0.0 and az == 0.0


def test_tide_off_the_line_is_the_difference_of_two_pulls():
    """Anywhere: the body's pull minus its pull on the Earth's centre, computed the naive way in long double."""
    fp = _fixed(moon=(2.0e8, -3.0e8, 1.0e8), gm_sun=thirdbody.GM_SUN, sun=(1.0e11, 1.0e11, 2.0e10))
    b = int(fp[forces.TIDE])
    for r in ([4.2e7, 1.0e6, -2.0e6], [1.0e7, 3.0e7, 0.0], [9.0e7, -1.0e7, 5.0e6]):
        got = np.array(thirdbody.accel(*r, 0.0, fp, b))
        want = np.zeros(3, dtype=np.longdouble)
        for gm, R in ((thirdbody.GM_MOON, fp[b + thirdbody.MX:b + thirdbody.MX + 3]),
                      (thirdbody.GM_SUN, fp[b + thirdbody.SX:b + thirdbody.SX + 3])):
            R, rr = np.asarray(R, np.longdouble), np.asarray(r, np.longdouble)
            d = R - rr
            want += np.longdouble(gm) * (d / np.sqrt(d @ d) ** 3 - R / np.sqrt(R @ R) ** 3)
        np.testing.assert_allclose(got, np.asarray(want, float), rtol=1e-9, atol=1e-18)


def _potential_45_digits(fp, b, r):
    """U of the module docstring in 45-digit decimal arithmetic (the reference for round-off)."""
    getcontext().prec = 45
    u = Decimal(0)
    for gm, o in ((thirdbody.GM_MOON, thirdbody.MX), (thirdbody.GM_SUN, thirdbody.SX)):
        R, rr = [Decimal(float(v)) for v in fp[b + o:b + o + 3]], [Decimal(float(v)) for v in r]
        d = sum((R[i] - rr[i]) ** 2 for i in range(3)).sqrt()
        RR = sum(x * x for x in R).sqrt()
        u -= Decimal(gm) * (1 / d - 1 / RR - sum(rr[i] * R[i] for i in range(3)) / RR**3)
    return u


def test_tide_potential_is_minus_the_acceleration_integrated():
    """a = -grad U (central differences, 1e-6); U and U(r) - U(r0) against 45 digits: potential_change to
    1e-13 (measured 6e-14), U itself to 1e-10 (its first-order terms cancel: 1e-11 measured for the Sun)."""
    fp = _fixed(moon=(2.0e8, -3.0e8, 1.0e8), gm_sun=thirdbody.GM_SUN, sun=(1.0e11, 1.0e11, 2.0e10))
    b = int(fp[forces.TIDE])
    thirdbody.positions(0.0, fp, b)
    r = np.array([4.2e7, 1.0e6, -2.0e6])
    a = np.array(thirdbody.accel(*r, 0.0, fp, b))
    h = 1.0e3
    grad = [(thirdbody.potential(*(r + h * e), 0.0, fp, b) - thirdbody.potential(*(r - h * e), 0.0, fp, b)) / (2 * h)
            for e in np.eye(3)]
    np.testing.assert_allclose(-np.array(grad), a, rtol=1e-6)
    exact = _potential_45_digits(fp, b, r)
    dU_exact = float(exact - _potential_45_digits(fp, b, [r[0], 0.0, 0.0]))
    assert thirdbody.potential(*r, 0.0, fp, b) == pytest.approx(float(exact), rel=1e-10)
    assert thirdbody.potential_change(r[0], 0.0, r[1], r[2], 0.0, fp, b) == pytest.approx(dU_exact, rel=1e-13)
    gx, gy, gz = thirdbody.gradient_diag(*r, 0.0, fp, b)
    for g, e in zip((gx, gy, gz), np.eye(3)):
        num = (thirdbody.accel(*(r + h * e), 0.0, fp, b)[int(np.argmax(e))]
               - thirdbody.accel(*(r - h * e), 0.0, fp, b)[int(np.argmax(e))]) / (2 * h)
        assert g == pytest.approx(num, rel=1e-6)


def test_radial_field_functions_carry_the_tide():
    """radial, potential_slope and lateral_gradients add the tide's x component and gradients on the x axis."""
    base, fp = forces.field(7.29e-5, MU), _fixed(Omega=7.29e-5, gm_sun=thirdbody.GM_SUN)
    b, r = int(fp[forces.TIDE]), 4.2e7
    tx = thirdbody.accel(r, 0.0, 0.0, 0.0, fp, b)[0]
    assert forces.radial(r, 0.0, fp) - forces.radial(r, 0.0, base) == pytest.approx(tx, rel=1e-9)
    slope = forces.potential_slope(r, r + 1.0, 0.0, fp) - forces.potential_slope(r, r + 1.0, 0.0, base)
    assert slope == pytest.approx(-tx, rel=1e-6)
    yy, zz = np.subtract(forces.lateral_gradients(r, 0.0, fp), forces.lateral_gradients(r, 0.0, base))
    _, gy, gz = thirdbody.gradient_diag(r, 0.0, 0.0, 0.0, fp, b)
    assert (yy, zz) == pytest.approx((gy, gz), rel=1e-6)


def test_the_table_turns_with_the_frame():
    """A body fixed in the table's frame goes round the rotating frame once per 2 pi / Omega, backwards."""
    Om = 2 * math.pi / 86164.0
    fp = _fixed(Omega=Om)
    b = int(fp[forces.TIDE])
    for t in (0.0, 6 * 3600.0, 10 * 3600.0):
        m = thirdbody.positions(t, fp, b)[0]
        assert m == pytest.approx([D_MOON * math.cos(Om * t), -D_MOON * math.sin(Om * t), 0.0], abs=1e-6)


def test_interpolated_ephemeris_matches_skyfield():
    """The run's table (hourly rows, 4-point Lagrange, turned by theta0 + Omega t) against skyfield's own
    positions at times between the rows, turned the same way: within 1e-9 of the distance for the Moon and
    1e-11 for the Sun (measured: see the assertion message)."""
    epoch, Om = "2030-03-20T06:00:00", 2 * math.pi / (23.9344696 * 3600.0)
    block = ephemeris.tide_block(epoch, 0.0, 3 * 86400.0, True, True)
    fp = forces.field(Om, MU, tide=block)
    b = int(fp[forces.TIDE])
    t = np.array([0.37, 5.5, 17.25, 40.9, 71.1]) * 3600.0
    moon, sun = ephemeris.positions(epoch, t)
    th = ephemeris.sidereal_angle(epoch) + Om * t
    c, s = np.cos(th), np.sin(th)
    errs = []
    for k, (body, tol) in enumerate(((moon, 1e-9), (sun, 1e-11))):
        want = np.array([c * body[0] + s * body[1], -s * body[0] + c * body[1], body[2]])
        got = np.array([thirdbody.positions(ti, fp, b)[k] for ti in t]).T
        err = float(np.max(np.linalg.norm(got - want, axis=0) / np.linalg.norm(want, axis=0)))
        errs.append(err)
        assert err < tol, f"relative position error {errs}"


def test_ephemeris_moon_distance_is_the_moons():
    """DE421's Moon stays between perigee and apogee (356,000 - 407,000 km) over a month; the Sun near 1 AU."""
    moon, sun = ephemeris.positions("2030-01-01T00:00:00", np.arange(0, 30 * 86400.0, 21600.0))
    dm, ds = np.linalg.norm(moon, axis=0) / 1e3, np.linalg.norm(sun, axis=0) / 1.495978707e11
    assert 355e3 < dm.min() < dm.max() < 407e3
    assert 0.98 < ds.min() < ds.max() < 1.02


def test_field_without_environment_is_the_old_one():
    """With the tides off the field has its four force slots and a zero tide slot; the static part of a tidal
    field equals the field without the tide in every force function."""
    fp0 = to_params(sepipe.compose([])).field
    assert fp0.size == len(forces.LAYOUT) and fp0[forces.TIDE] == 0.0
    fp = to_params(sepipe.compose(["environment.moon=true", "environment.sun=true"])).field
    st = forces.static(fp)
    for r in (6.4e6, 4.2e7, 9.0e7):
        assert forces.radial(r, 100.0, st) == forces.radial(r, 100.0, fp0)
        assert forces.accel3(r, 1e3, 2e3, 100.0, st) == forces.accel3(r, 1e3, 2e3, 100.0, fp0)


@pytest.mark.parametrize("override, key", [
    ("environment.epoch=2100-01-01T00:00:00", "environment.epoch"),
    ("environment.epoch=not-a-date", "environment.epoch"),
    ("environment.longitude_deg=400", "environment.longitude_deg"),
])
def test_bad_environment_names_the_key(override, key):
    with pytest.raises(ValueError, match=key):
        sepipe.compose(["environment.moon=true", override])


def test_epoch_near_the_end_of_the_span_counts_the_run():
    """An epoch inside DE421 whose run would leave it is refused, naming the epoch and the span."""
    with pytest.raises(ValueError, match="environment.epoch.*DE421"):
        sepipe.compose(["environment.sun=true", "environment.epoch=2053-10-08T00:00:00", "sim.duration_h=48"])


def test_energy_changes_by_the_work_of_the_tides():
    """A free 48 h run under the Moon and the Sun: the rotating-frame energy changes by the work of the tides'
    time dependence (2.4 kJ), to the trapezoid's error in the work's quadrature: 2.3e-5 of it at 1-min samples,
    5.7e-4 at 5 min (measured; second order in the step)."""
    gaps = []
    for step in (1, 5):
        ds = sepipe.simulate(sepipe.compose(["constants=earth", "sim.duration_h=48", f"sim.output_step_min={step}",
                                             "environment.moon=true", "environment.sun=true"]))
        e, w = ds.energy_change.values, ds.environment_work.values
        assert np.abs(w).max() > 1e3
        gaps.append(np.abs(e - w).max() / np.abs(w).max())
    assert gaps[0] < 5e-5
    assert 15 < gaps[1] / gaps[0] < 35  # second order: 25 for a 5 times coarser step
