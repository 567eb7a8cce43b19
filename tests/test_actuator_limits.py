"""Issue 11, the counterweight actuator, the enforced stroke and rate limits and the sensor delay
(docs/derivation.md, 10, eqs. AC9-AC12): passivity, the exact-delay characteristic equation, the limits in
the time domain, the energy balance, and the compiled path against the Python one."""
import numpy as np
import pytest
import scipy.linalg as sla
from scipy.optimize import newton

import sepipe
from sepipe.physics.control import actuator
from sepipe.physics.discretization import assumed_modes
from sepipe.physics.control import closed_loop
from sepipe.physics.longitudinal.statics import solve_equilibrium
from sepipe.pipeline.parameters import to_params

DAY = 86400.0


@pytest.fixture(scope="module")
def model():
    p = to_params(sepipe.compose(["constants=consistent"]))
    m = assumed_modes.build(p, 8, basis="legendre_log")
    return m, solve_equilibrium(m).q


def _system(model, site, gain, **kw):
    m, q = model
    return actuator.ActuatorSystem(m, actuator.Feedback("tension", gain, centering_s=DAY, **kw), q, site=site)


def _first(sy):
    return closed_loop.locus(sy, np.linspace(0.0, sy.gain, 41), 1).eigenvalue[-1, 0]


def test_the_counterweight_winch_moves_only_the_counterweight(model):
    sy = _system(model, "counterweight", 1.0)
    assert sy.shift.sum() == 1.0 and sy.model.r0[sy.shift == 1.0][0] == sy.model.r0.max()
    assert sy.F0 < 0.0  # the tether pulls the counterweight inward
    assert sy.static_shift("counterweight") > 1.0 > sy.static_shift("station") > 0.0


@pytest.mark.parametrize("site", ["anchor", "counterweight"])
def test_no_mode_grows_without_a_delay(model, site):
    """The ideal-sensor law is the dashpot (AC4), which only dissipates."""
    sy = _system(model, site, 1.0)
    for g in (1e-3, 0.03, 0.3, 1.0, 3.0, 10.0):
        assert np.linalg.eigvals(sy.state_matrix(g)).real.max() < 0.0, g


def test_the_counterweight_damps_less_than_the_anchor(model):
    """Measured (N = 8): the anchor's optimum 0.178 decays at 3.35e-4 1/s, critically damped; the
    counterweight's optimum 1.85 at 5.1e-5 1/s (zeta 0.148)."""
    g_a, lam_a = closed_loop.optimal_gain(_system(model, "anchor", 1.0))
    g_c, lam_c = closed_loop.optimal_gain(_system(model, "counterweight", 1.0))
    assert g_a == pytest.approx(0.178, abs=0.002) and g_c == pytest.approx(1.85, abs=0.02)
    assert -lam_c.real == pytest.approx(5.10e-5, rel=0.01) and -lam_a.real > 6.0 * -lam_c.real


def _exact_delay_root(sy, tau, guess):
    """First-mode root of the linearized loop with a pure delay tau, from the matrix determinant lemma:
    P0(lam) x = e_b (e^(-lam tau) - 1) dT_a . x has a solution iff 1 - (e^(-lam tau) - 1) dT_a P0^-1 e_b = 0,
    P0 = lam^2 M_b + lam C_b + K_b the ideal-sensor (dashpot) matrix (AC7, AC12)."""
    n, n1 = sy.n, sy.n + 1
    K = np.block([[sy.H, -sy.e[:, None]], [-sy.e[None, :], np.array([[sy.kappa - sy.S]])]])
    C = np.zeros((n1, n1))
    C[n, n] = sy.c
    dTa = np.append(sy.alpha @ sy.H + sy.e, sy.S - sy.alpha @ sy.e)
    eb = np.zeros(n1)
    eb[n] = 1.0

    def f(lam):
        P0 = lam**2 * sy.M + lam * C + K
        return 1.0 - (np.exp(-lam * tau) - 1.0) * (dTa @ np.linalg.solve(P0, eb))

    return newton(f, guess, tol=1e-16, maxiter=100)


@pytest.mark.parametrize("site, gain", [("anchor", 0.1), ("counterweight", 1.85)])
def test_the_lag_chain_tends_to_the_pure_delay(model, site, gain):
    """k lags of tau/k against the exact e^(-lam tau) for the first mode, tau = 300 s (a twentieth of the
    period). The chain's error falls like 1/k: measured 1.35 % (anchor) and 1.20 % (counterweight) of the
    delay's effect with k = 4, 0.084 % and 0.075 % with k = 64."""
    tau = 300.0
    lam0 = _first(_system(model, site, gain))
    near = _first(_system(model, site, gain, delay_s=tau, stages=64))
    exact = _exact_delay_root(_system(model, site, gain), tau, near)
    assert abs(exact - lam0) > 1e-3 * abs(lam0)  # the delay matters at this size
    for stages, tol in ((4, 0.02), (64, 0.002)):
        lam = _first(_system(model, site, gain, delay_s=tau, stages=stages))
        assert abs(lam - exact) < tol * abs(exact - lam0), stages


def test_a_delay_destabilizes_short_modes(model):
    """Delayed boundary feedback pumps the modes whose period is comparable with the delay (Datko 1986).
    At N = 8, the anchor at g = 0.178: stable with 10 s, growing with 60 s (measured +9.7e-4 1/s, the
    2.3-min mode), while the first mode stays damped."""
    assert np.linalg.eigvals(_system(model, "anchor", 0.178, delay_s=10.0).state_matrix()).real.max() < 0.0
    sy = _system(model, "anchor", 0.178, delay_s=60.0)
    lam = np.linalg.eigvals(sy.state_matrix())
    worst = lam[np.argmax(lam.real)]
    assert worst.real > 1e-4 and 2 * np.pi / abs(worst.imag) < 600.0
    assert _first(sy).real < -2e-4


@pytest.fixture(scope="module")
def limited(model):
    """Anchor (gain 0.178) and counterweight (1.85) from a 40 km station offset (static shape), 8 h, with a
    rate limit of 2 m/s, a stroke of 8 km and a 10 s sensor: compiled, and the first 40 min with scipy."""
    m, q = model
    out = {}
    offset = np.linalg.solve(m.stiffness(q), m.probes["station"])
    offset *= 40e3 / (m.probes["station"] @ offset)
    t = np.linspace(0.0, 8 * 3600.0, 481)
    for site, gain in (("anchor", 0.178), ("counterweight", 1.85)):
        sy = _system(model, site, gain, max_rate_m_s=2.0, max_stroke_m=8e3, delay_s=10.0)
        q0 = q + offset
        x0 = np.concatenate([q0, [0.0], np.zeros(m.n + 1), sy.initial_sensor(q0, 0.0)])
        atol = np.concatenate([np.full(m.n + 1, 1e-4), np.full(m.n + 1, 1e-6), np.full(sy.lags, 1e-4), [1e-3]])
        out[site] = (sy, t, actuator.simulate(sy, x0, t, rtol=1e-10, atol=atol)[0],
                     actuator.simulate(sy, x0, t[:41], rtol=1e-10, atol=atol, backend="scipy")[0])
    return out


@pytest.mark.parametrize("site", ["anchor", "counterweight"])
def test_the_limits_hold(limited, site):
    sy, t, X, _ = limited[site]
    n = sy.n
    b, bdot = X[n], X[2 * n + 1]
    cmd, raw = sy.command(b, X[2 * n + 1 + sy.lags])
    held = (np.abs(raw) > 2.0) & (np.abs(cmd) == 2.0) & (t > 60.0)  # (b starts at rest)
    assert held.mean() > 0.05  # saturated for part of the run
    # b relaxes to the clipped command in m_res / C (1.2 s for the anchor, 20 s for the counterweight);
    # DOP853 steps at about the anchor's stability limit, so its sampled rate scatters about the limit:
    # measured 2.0 +- 0.01
    assert np.abs(bdot).max() == pytest.approx(2.0, rel=1e-2)
    settle = int(np.ceil(10 * sy.residual_mass / sy.c / (t[1] - t[0])))
    steady = held & (np.convolve(held, np.ones(settle + 1), "full")[:held.size] == settle + 1)
    assert steady.sum() > 10 and np.abs(np.abs(bdot[steady]).mean() - 2.0) < 1e-3
    assert np.abs(b).max() < 8e3 * (1 + 1e-3)


@pytest.mark.parametrize("site", ["anchor", "counterweight"])
def test_energy_changes_by_the_actuator_work_with_limits_and_delay(limited, site):
    sy, _, X, _ = limited[site]
    E = np.array([sy.energy(X[:-1, j]) for j in range(0, X.shape[1], 20)])
    W = X[-1, ::20]
    assert np.max(np.abs(E - E[0] - W)) < 1e-7 * np.max(np.abs(W))


@pytest.mark.parametrize("site", ["anchor", "counterweight"])
def test_compiled_and_python_paths_agree_with_limits_and_delay(limited, site):
    """Positions and the work to 1e-4 of their range (measured 2e-5); the velocities only to 1 %: where the
    clip switches, the rate has a kink that DOP853 steps across (both paths scatter there by up to 1 % at
    rtol 1e-10 and agree to 5e-5 at rtol 1e-12, measured)."""
    rel = _rows(limited, site)
    n1 = limited[site][0].n + 1
    assert rel[:n1].max() < 1e-4 and rel[-1] < 1e-4 and rel[n1:2 * n1].max() < 1e-2


def test_python_rhs_has_the_dashpot_as_its_ideal_limit(model):
    """No limits and no delay: F = F_0 - kappa b - C bdot exactly (AC4 = AC9 without clip and sensor)."""
    sy = _system(model, "anchor", 0.3)
    rng = np.random.default_rng(1)
    q, b, bdot = sy.q_ref + rng.normal(0, 100.0, sy.n), 250.0, 0.7
    assert sy.actuator_force(b, bdot, q) == pytest.approx(sy.actuator_force(b, bdot), rel=1e-12)
    y = np.concatenate([q, [b], np.zeros(sy.n), [bdot], [0.0]])
    acc = sy.rhs(0.0, y)[sy.n + 1:2 * sy.n + 2]
    Q = sy.ribbon_forces(q, b)
    Q[-1] += sy.actuator_force(b, bdot)
    np.testing.assert_allclose(acc, sla.cho_solve(sy.cho, Q), rtol=1e-12)


@pytest.mark.parametrize("site", ["anchor", "counterweight"])
def test_a_run_names_the_actuator_and_reports_the_limits(site):
    cfg = sepipe.compose(["constants=consistent", "case=station_offset", "model.basis=legendre_log",
                          "model.n_modes=8", "sim.duration_h=4", "sim.output_step_min=10",
                          f"control.actuator={site}", "control.max_rate_m_s=3", "control.delay_s=5"])
    ds = sepipe.simulate(cfg)
    assert ds.attrs["control_actuator"] == site and ds.attrs["control_delay_s"] == 5.0
    assert ds.attrs["rate_limited_fraction"] > 0.0 and ds.attrs["rate_exceeded"] == 0
    assert ds.attrs["energy_balance_relative"] < 1e-8
    for name in ("actuator_displacement", "actuator_rate", "actuator_command", "actuator_force",
                 "actuator_power", "actuator_work", "actuator_tension", "station_quasi_static"):
        assert name in ds and ds[name].dims == ("time",)
    assert ("anchor_work" in ds) == (site == "anchor")
    assert np.abs(ds.actuator_rate).max() <= 3.0 * (1 + 1e-3)


def _rows(limited, site):
    sy, _, X, Y = limited[site]
    a = X[:, :Y.shape[1]]
    return np.max(np.abs(a - Y), axis=1) / (np.max(np.abs(a), axis=1) + 1e-300)
