"""Moving climbers (sepipe.physics.transit.profile, sepipe.physics.transit.climbers; docs/derivation.md section 9)."""
import numpy as np
import pytest

import sepipe
from sepipe.physics.discretization import assumed_modes
from sepipe.physics.transit import climbers
from sepipe.physics.longitudinal import integrate
from sepipe.physics.transit import solve as transit_solve
from sepipe.physics.longitudinal.statics import solve_equilibrium
from sepipe.physics.transit.profile import Transit
from sepipe.pipeline.parameters import to_params

N = 6


@pytest.fixture(scope="module")
def params():
    return to_params(sepipe.compose(["constants=consistent"]))  # climber mass 0 in the config


# --- the profile (MC1) ---------------------------------------------------------------------------------------

@pytest.mark.parametrize("start, end", [(2.0e7, 3.0e7), (3.0e7, 2.0e7)])
def test_profile_is_trapezoidal(start, end):
    tr = Transit(start, end, speed_m_s=50.0, ramp_s=1000.0, depart_s=500.0, dwell_s=100.0)
    d = np.sign(end - start)
    assert tr.arrival_s == pytest.approx(500.0 + 1.0e7 / 50.0 + 1000.0, rel=1e-15)
    assert tr.finish_s == tr.arrival_s + 100.0
    t = np.linspace(0.0, tr.arrival_s + 1000.0, 200001)
    s, v, a = tr.position(t), tr.speed(t), tr.acceleration(t)
    assert s[0] == start and s[-1] == end and np.all(d * np.diff(s) >= 0.0)  # monotone, start -> end
    # continuous: |ds| <= max speed * dt (+ round-off of 3e7 m)
    assert np.max(np.abs(np.diff(s))) <= 50.0 * (t[1] - t[0]) + 1e-8
    assert np.max(np.abs(v)) == pytest.approx(50.0, rel=1e-12)
    # speed is the derivative of position, acceleration that of speed (centred differences; the trapezoid's
    # corners make the worst case O(a dt) = 0.05 * 0.15 m/s)
    np.testing.assert_allclose(np.gradient(s, t), v, atol=0.01)
    np.testing.assert_allclose(d * a[(t > 500) & (t < 1500)], 0.05)
    assert np.all(a[(t > 1600) & (t < tr.arrival_s - 1100)] == 0.0)
    np.testing.assert_allclose(d * a[(t > tr.arrival_s - 900) & (t < tr.arrival_s)], -0.05)
    assert np.all(v[t < 500] == 0) and np.all(v[t >= tr.arrival_s] == 0)
    # scalar fast path and the inverse agree with the vectorised profile
    for ti in (700.0, 5.0e4, tr.arrival_s - 10.0):
        assert tr.state(ti) == pytest.approx((tr.position(ti), tr.speed(ti), tr.acceleration(ti)), rel=1e-14)
        assert tr.time_at(float(tr.position(ti))) == pytest.approx(ti, rel=1e-12)


def test_too_short_trip_names_the_ramp():
    with pytest.raises(ValueError, match="ramp_s"):
        Transit(2.0e7, 2.0e7 + 4.0e4, speed_m_s=50.0, ramp_s=1000.0)  # ramps alone need 50 km
    Transit(2.0e7, 2.0e7 + 5.0e4, speed_m_s=50.0, ramp_s=1000.0)  # exactly enough: triangle profile


# --- rows and the static limit -------------------------------------------------------------------------------

@pytest.mark.parametrize("basis", ["sine", "legendre", "legendre_log"])
def test_rows_curvature_and_model_check(params, basis):
    rows = climbers.rows_for(assumed_modes.build(params, N, basis=basis), basis)
    for s in (0.3 * params.L01, 0.95 * params.L01, params.L01 + 0.4 * params.L02):
        g = rows.segment(s)
        fd = (rows.jet(s + 1.0, g)[1] - rows.jet(s - 1.0, g)[1]) / 2.0
        # centred difference with h = 1 m: truncation ~ h^2 j'''' ~ 1e-14, round-off eps |j'| / h ~ 1e-9 rel
        np.testing.assert_allclose(rows.jet(s, g)[2], fd, rtol=0, atol=1e-8 * np.max(np.abs(fd)))
    # j is continuous at the station, j' is not
    lo, up = rows.jet(params.L01, 0), rows.jet(params.L01, 1)
    np.testing.assert_array_equal(lo[0], up[0])
    assert np.max(np.abs(lo[1] - up[1])) > 1e-9
    other = "sine" if basis != "sine" else "legendre"
    with pytest.raises(ValueError, match="basis"):
        climbers.rows_for(assumed_modes.build(params, N, basis=basis), other)


def test_parked_climber_is_the_static_climber_with_inertia(params):
    m_e, d_e, T = 1000.0, 2.0e7, 12 * 3600.0
    static = assumed_modes.build(params.with_(m_e=m_e, d_e=d_e, climber_inertia=True), N)
    ref = integrate.integrate(static, np.zeros(2 * N), np.zeros(2 * N), T, 73, backend="scipy", rtol=1e-10,
                              atol_m=1e-6)
    ribbon = assumed_modes.build(params, N)
    parked = Transit(d_e, d_e + 1.0e6, 50.0, 100.0, depart_s=2 * T)  # departs after the run
    run = transit_solve.simulate(climbers.TransitSystem(ribbon, climbers.rows_for(ribbon), [parked], [m_e]),
                            np.zeros(2 * N), np.zeros(2 * N), T, 73, rtol=1e-10, atol_m=1e-6)
    st = ribbon.probes["station"]
    # same ODE, same scheme and tolerances (step sequences differ slightly: the work is part of our state):
    # measured 2e-6 m over a 3.3 km response; an omitted m j j^T (no radial inertia) gives ~tens of m
    assert np.max(np.abs(st @ run.q - st @ ref.q)) < 1e-4
    assert np.max(np.abs(run.qdot - ref.qdot)) < 1e-7
    assert np.all(run.work == 0.0) and np.all(run.power == 0.0)
    # E is the static model's Jacobi integral (same potential up to the constant m U(r0(d_e)))
    E_static = np.array([static.energy(q, v) for q, v in zip(ref.q.T, ref.qdot.T)])
    T_max = max(0.5 * v @ (static.M @ v) for v in ref.qdot.T)  # 2.9e5 J
    E_ours = np.array([static.energy(q, v) for q, v in zip(run.q.T, run.qdot.T)])
    # on the same states our E and the static model's E agree to round-off (measured 7.7e-7 J = 3e-12 T_max)
    np.testing.assert_allclose(run.energy - run.energy[0], E_ours - E_ours[0], atol=1e-10 * T_max)
    # and both runs conserve it to the integration error (measured 1.8e-2 J = 6e-8 T_max at rtol 1e-10)
    assert np.max(np.abs(E_static - E_static[0])) < 1e-6 * T_max
    assert np.max(np.abs(E_ours - E_ours[0])) < 1e-6 * T_max


# --- a fast crossing of the station: energy balance and the kink ---------------------------------------------

CROSS = dict(mass=1.0e4, half=2.0e5, speed=200.0, ramp=200.0)  # 10 t, station -+200 km at 720 km/h


def _crossing(params, rows, ribbon, T, n_out, rtol=1e-10):
    c = CROSS
    tr = Transit(params.L01 - c["half"], params.L01 + c["half"], c["speed"], c["ramp"])
    return transit_solve.simulate(climbers.TransitSystem(ribbon, rows, [tr], [c["mass"]]), np.zeros(2 * N),
                             np.zeros(2 * N), T, n_out, rtol=rtol, atol_m=1e-4 * rtol / 1e-9,
                             atol_J=1e-3 * rtol / 1e-9), tr


@pytest.fixture(scope="module")
def crossing(params):
    ribbon = assumed_modes.build(params, N, basis="legendre")
    rows = climbers.rows_for(ribbon, "legendre")
    return ribbon, rows, {rtol: _crossing(params, rows, ribbon, 3000.0, 3001, rtol) for rtol in (1e-8, 1e-10)}


def test_energy_balance(crossing):
    ribbon, rows, runs = crossing
    for rtol, (run, tr) in runs.items():
        W = run.work.sum(axis=0)
        err = np.max(np.abs(run.energy - run.energy[0] - W))
        scale = np.max(np.abs(W))  # 2.0e8 J: mostly the climber's 1/2 m v^2
        # DOP853 controls the local error of every component, the work included, to ~rtol of its size; the
        # global error accumulates over the ~10^3 steps, mostly in the 1 m/s^2 ramp-up: measured err / scale
        # = 9.4e-8 (rtol 1e-8), 7.5e-9 (1e-9), 1.4e-9 (1e-10), i.e. 9-14 rtol. A sign error in any velocity
        # term of (MC6) breaks the balance by > 1e-4.
        assert err < 20 * rtol * scale, (rtol, err, scale)
    assert np.all(np.diff(run.work[0][run.t > tr.arrival_s]) == 0.0)


def test_crossing_the_station(params, crossing):
    ribbon, rows, runs = crossing
    run, tr = runs[1e-10]
    tc = tr.time_at(params.L01)
    assert tc == pytest.approx(1100.0) and tc in run.events
    st = ribbon.probes["station"]
    i = int(np.argmin(np.abs(run.t - tc)))
    vS = st @ run.qdot
    # Reference without a kink: j blended from the lower to the upper rows over +-100 m (C2 quintic step), a
    # smooth system the integrator resolves. As the blend shrinks it tends to the impulse of (MC12); at
    # +-100 m (1 s of travel) the station velocity 1 s after the crossing agrees to 4.6e-9 m/s and the work to
    # 5.5e-3 J (measured); an integration that just switches j' with qdot continuous is off by the impulse.
    L, delta = params.L01, 100.0

    def jet(s, seg):
        lo, up = rows.jet(s, 0), rows.jet(s, 1)
        x = np.clip((s - (L - delta)) / (2 * delta), 0.0, 1.0)
        w0, w1, w2 = (6 * x**5 - 15 * x**4 + 10 * x**3, (30 * x**4 - 60 * x**3 + 30 * x**2) / (2 * delta),
                      (120 * x**3 - 180 * x**2 + 60 * x) / (2 * delta) ** 2)
        return ((1 - w0) * lo[0] + w0 * up[0], (1 - w0) * lo[1] + w0 * up[1] + w1 * (up[0] - lo[0]),
                (1 - w0) * lo[2] + w0 * up[2] + 2 * w1 * (up[1] - lo[1]) + w2 * (up[0] - lo[0]))

    smooth = climbers.Rows(n=rows.n, kinks=np.array([L - delta, L + delta]), segment=lambda s: 0, jet=jet)
    ref, _ = _crossing(params, smooth, ribbon, run.t[i + 1], 2)
    assert abs(st @ ref.qdot[:, -1] - vS[i + 1]) < 1e-6
    assert abs(ref.work[0, -1] - run.work[0, i + 1]) < 1e-6 * np.max(np.abs(run.work))
    # The station's own velocity barely jumps: the impulse m s' (b+ - b-) reaches it through the
    # station's effective mass (MC12). One-sided linear extrapolations to tc from 2 s on either side
    # differ by the jump plus O(jerk dt^2); measured 5.4e-4 m/s against max |vS| = 7.1 m/s.
    left, right = 2 * vS[i - 1] - vS[i - 2], 2 * vS[i + 1] - vS[i + 2]
    assert abs(right - left) < 2e-3 * np.max(np.abs(vS))


# --- a slow transit follows the static equilibrium -----------------------------------------------------------

def test_slow_transit_tracks_equilibrium(params):
    m, T1 = 5000.0, 5.76 * 3600.0  # first period (N = 6, legendre, 5 t climber at 21000 km: 5.760 h)
    ribbon = assumed_modes.build(params, N, basis="legendre")
    st = ribbon.probes["station"]

    def x_eq(s):  # station displacement of the static-climber equilibrium at s (m)
        model = assumed_modes.build(params.with_(m_e=m, d_e=s), N, basis="legendre")
        return solve_equilibrium(model).q

    tr = Transit(2.0e7, 2.5e7, 25.0, 2 * T1)  # 5000 km in 2.4e5 s = 11.6 T1, ramps of 2 T1
    sys_ = climbers.TransitSystem(ribbon, climbers.rows_for(ribbon, "legendre"), [tr], [m])
    run = transit_solve.simulate(sys_, x_eq(2.0e7), np.zeros(2 * N), tr.arrival_s, 401, rtol=1e-8)
    ss = np.linspace(2.0e7, 2.5e7, 6)
    xs = np.array([st @ x_eq(s) for s in ss])
    assert xs[-1] - xs[0] > 3000.0  # the equilibrium path moves the station by 3.5 km
    dev = np.interp(ss, run.position[0], st @ run.q) - xs
    # Excitation ~ (T1 / time scale of the load)^2 times the equilibrium change over that time: ramps of
    # 2 T1 make the acceleration onsets nearly adiabatic (a 1 h ramp at 50 m/s leaves 740 m of free
    # oscillation). Measured max |dev| = 7.3 m at the six positions (0.2 % of the 3369 m path); 2 (T1/2 T1)^2
    # / (2 pi)^2 ~ 1 % of the equilibrium change over one ramp (about 800 m) bounds it by ~10 m.
    assert np.max(np.abs(dev)) < 15.0, dev
