"""Every (system, path) pair on the same states: the compiled C callback, called with the arguments its solver
packs (sepipe.physics.runtime.kernel_args), against the Python reference of the same system, with and without the J2 force
and with sunlight's pressure (a surface force on the area weights, time-dependent: the Sun's table of the default
epoch) (1e-12 of each block's scale: the two differ only in the order of their sums and in M^-1 folded into the
compiled matrices).
"""
from __future__ import annotations

import numpy as np
import pytest

import sepipe
from sepipe.physics.control import actuator
from sepipe.physics.control import kernels as actuator_kernels
from sepipe.physics.discretization import assumed_modes
from sepipe.physics.transit import climbers
from sepipe.physics.runtime import kernel_args
from sepipe.physics.discretization import fem
from sepipe.physics.longitudinal import integrate
from sepipe.physics.longitudinal import kernels
from sepipe.physics.planar import kernels as planar_kernels
from sepipe.physics.planar import solve as planar_solve
from sepipe.physics.transit import kernels as transit_kernels
from sepipe.physics.transit import solve as transit_solve
from sepipe.physics.control.actuator import ActuatorSystem, Feedback
from sepipe.physics.control.controlled_transit import ControlledTransit
from sepipe.physics.planar.model import PlanarModel
from sepipe.physics.planar.transit import PlanarTransitSystem
from sepipe.physics.longitudinal.statics import solve_equilibrium
from sepipe.physics.transit.profile import Transit
from sepipe.pipeline.parameters import to_params

RNG = np.random.default_rng(7)
TOL = 1e-12


ENVIRONMENTS = {"spherical": [], "j2": ["environment.j2=true"],
                # the Sun's table must cover the latest time a system asks (planar_transit: up to 80 h)
                "srp": ["environment.solar_pressure=true", "sim.duration_h=100"],
                "srp_out_of_plane": ["environment.solar_pressure=true", "sim.duration_h=100",
                                     "environment.srp_face=out_of_plane", "environment.srp_specular=0.3"]}


def _params(env):
    """Parameters of the consistent preset with the environment ``env`` (a key of ENVIRONMENTS; True/False: J2)."""
    env = {True: "j2", False: "spherical"}.get(env, env)
    return to_params(sepipe.compose(["constants=consistent", *ENVIRONMENTS[env]]))


def _state(n, scale_q=2e3, scale_v=2.0):
    return np.concatenate([RNG.normal(0, scale_q, n), RNG.normal(0, scale_v, n)])


def _close(a, b, blocks):
    """|a - b| <= TOL * scale within each block of the derivative vector: a slice (scale max|b| there) or a
    (slice, scale) pair where the block is a small difference of large terms."""
    for sl in blocks:
        sl, scale = sl if isinstance(sl, tuple) else (sl, np.max(np.abs(b[sl])) or 1.0)
        assert np.max(np.abs(a[sl] - b[sl])) <= TOL * scale, (sl, np.max(np.abs(a[sl] - b[sl])) / scale)


def free_assumed_modes(p):
    model = assumed_modes.build(p, 6, basis="legendre_log")
    y, n = _state(model.n), model.n
    ref = integrate.make_rhs(model, loads=(lambda t, q: np.zeros(n),))(100.0, y)  # the Python composition
    fast = kernels.rhs_c(100.0, y, kernel_args.pack("longitudinal", 2 * n, *integrate._compiled_args(model)))
    return fast, ref, [slice(0, n), slice(n, 2 * n)]


def free_fem(p):
    model = fem.build(p, 60)
    y, n = _state(model.n), model.n
    ref = integrate.make_rhs(model, loads=(lambda t, q: np.zeros(n),))(100.0, y)  # Python sparse products
    fast = integrate.make_rhs(model)(100.0, y)  # kernels.fem_force, compiled
    return fast, ref, [slice(0, n), slice(n, 2 * n)]


def _actuated(p, site, delay_s=20.0):
    model = assumed_modes.build(p, 6, basis="legendre_log")
    q_ref = solve_equilibrium(model).q
    return ActuatorSystem(model, Feedback("tension", 0.5, centering_s=86400.0, max_stroke_m=1e5, max_rate_m_s=20.0,
                                          delay_s=delay_s), q_ref, site)


def _control(p, site):
    sy = _actuated(p, site)
    n1 = sy.n + 1
    x = np.concatenate([sy.q_ref, [0.0]]) + _state(n1, 500.0)[:n1]
    v = _state(n1)[n1:]
    y = np.concatenate([x, v, sy.initial_sensor(x[:-1], x[-1]) + RNG.normal(0, 50.0, sy.lags), [0.0]])
    ref = sy.rhs(100.0, y)
    fast = actuator_kernels.rhs_c(100.0, y, kernel_args.pack("actuator", y.size, *actuator.compiled_args(sy)))
    lags = slice(2 * n1, 2 * n1 + sy.lags)  # rates (k / tau)(T_prev - z): differences of tensions ~ 1e5 N
    return fast, ref, [slice(0, n1), slice(n1, 2 * n1), (lags, sy.lags / sy.fb.delay_s * np.max(np.abs(y[lags]))),
                       slice(-1, None)]


def control_anchor(p):
    return _control(p, "anchor")


def control_counterweight(p):
    return _control(p, "counterweight")


def _mid_interval(system, duration):
    edges = np.concatenate([[0.0], transit_solve.event_times(system, duration), [duration]])
    i = int(np.argmax(np.diff(edges)))
    return edges[i], edges[i + 1]


def transit(p):
    ribbon = assumed_modes.build(p, 6, basis="legendre")
    moves = [Transit(p.L01 - 1.0e6, p.L01 + 1.0e6, 500 / 3.6, 300.0),
             Transit(p.L01 + 3.0e6, p.L01 + 0.5e6, 400 / 3.6, 300.0, depart_s=1800.0)]
    sy = climbers.TransitSystem(ribbon, climbers.rows_for(ribbon, "legendre"), moves, [2000.0, 2000.0])
    ta, tb = _mid_interval(sy, 8 * 3600.0)
    t, n, k = 0.5 * (ta + tb), ribbon.n, 2
    y = np.concatenate([_state(n), np.zeros(k)])
    segs = sy.segments(t)
    qdd, F, P = sy.evaluate(t, y[:n], y[n:2 * n], segs)
    ref = np.concatenate([y[n:2 * n], qdd, P])
    path = transit_solve._Cyrk(sy)
    fast = transit_kernels.rhs_c(t, y, kernel_args.pack("transit", y.size, *path._args(segs, ta, tb)))
    return fast, ref, [slice(0, n), slice(n, 2 * n), slice(2 * n, None)]


def controlled_transit(p):
    act = _actuated(p, "anchor", delay_s=0.0)
    rows = climbers.rows_for(act.model, "legendre_log")
    sy = ControlledTransit(act, rows, [Transit(0.0, 3000e3, 500 / 3.6, 600.0)], [2000.0])
    ta, tb = _mid_interval(sy, 4 * 3600.0)
    t, n, k = 0.5 * (ta + tb), sy.model.n, 1
    q = np.concatenate([act.q_ref, [0.0]]) + _state(n, 300.0)[:n]
    y = np.concatenate([q, _state(n)[n:], np.zeros(k + 1)])
    segs = sy.segments(t)
    qdd, Fc, powers = sy.evaluate(t, y[:n], y[n:2 * n], segs)
    ref = np.concatenate([y[n:2 * n], qdd, powers])
    path = transit_solve._CyrkControlled(sy)
    fast = transit_kernels.controlled_rhs_c(t, y, kernel_args.pack("controlled_transit", y.size, *path._args(segs, ta, tb)))
    return fast, ref, [slice(0, n), slice(n, 2 * n), slice(2 * n, None)]


def _planar_free(p, out_of_plane):
    pm = PlanarModel(assumed_modes.build(p, 6, basis="legendre_log"), out_of_plane=out_of_plane)
    n = pm.n
    y = _state(n)
    ref = pm.rhs(100.0, y)
    fixed, packed = planar_solve.kernel_arrays(pm)
    m, seg, prof = planar_solve._no_climbers()
    fast = planar_kernels.rhs_c(100.0, y, kernel_args.pack("planar", y.size, *fixed, m, seg, prof, *packed))
    return fast, ref, [slice(0, n), slice(n, 2 * n)]


def planar_in_plane(p):
    return _planar_free(p, False)


def planar_3d(p):
    return _planar_free(p, True)


def planar_transit(p):
    base = assumed_modes.build(p, 6, basis="legendre_log")
    pm = PlanarModel(base, out_of_plane=True)
    sy = PlanarTransitSystem(pm, climbers.rows_for(base, "legendre_log"),
                             [Transit(0.0, p.L01, 500 / 3.6, 600.0)], [2000.0])
    ta, tb = _mid_interval(sy, 80 * 3600.0)
    t, n, k = 0.5 * (ta + tb), pm.n, 1
    y = np.concatenate([_state(n), np.zeros(k)])
    segs = sy.segments(t)
    qdd, G, P = sy.evaluate(t, y[:n], y[n:2 * n], segs)
    ref = np.concatenate([y[n:2 * n], qdd, P])
    path = planar_solve.CyrkPlanar(sy)
    fast = planar_kernels.rhs_c(t, y, kernel_args.pack("planar", y.size, *path._args(segs, ta, tb)))
    return fast, ref, [slice(0, n), slice(n, 2 * n), slice(2 * n, None)]


SYSTEMS = [free_assumed_modes, free_fem, control_anchor, control_counterweight, transit, controlled_transit,
           planar_in_plane, planar_3d, planar_transit]


@pytest.mark.parametrize("env", list(ENVIRONMENTS))
@pytest.mark.parametrize("system", SYSTEMS, ids=lambda f: f.__name__)
def test_compiled_path_equals_the_python_reference(system, env):
    fast, ref, blocks = system(_params(env))
    assert fast.shape == ref.shape
    _close(fast, ref, blocks)


@pytest.mark.parametrize("system", [free_assumed_modes, planar_3d, transit], ids=lambda f: f.__name__)
def test_the_j2_force_reaches_the_compiled_path(system):
    """The same state with and without J2 gives accelerations that differ by far more than the tolerance."""
    state = RNG.bit_generator.state
    fast0, _, blocks = system(_params(False))
    RNG.bit_generator.state = state
    fast1, _, _ = system(_params(True))
    acc = blocks[1]
    assert np.max(np.abs(fast1[acc] - fast0[acc])) > 1e-6 * np.max(np.abs(fast0[acc]))


@pytest.mark.parametrize("system", SYSTEMS, ids=lambda f: f.__name__)
def test_the_pressure_reaches_every_path_alike(system):
    """Sunlight's pressure changes the accelerations of the same (far from equilibrium) state by more than 1e-8 of
    their scale, 1e4 times the paths' agreement, and by the same amount on the compiled path and in the Python
    reference (to 2 TOL of the accelerations' scale, what the agreement of the totals allows)."""
    state = RNG.bit_generator.state
    fast0, ref0, blocks = system(_params("spherical"))
    RNG.bit_generator.state = state
    fast1, ref1, _ = system(_params("srp"))
    acc = blocks[1]
    scale = np.max(np.abs(ref0[acc]))
    d_fast, d_ref = fast1[acc] - fast0[acc], ref1[acc] - ref0[acc]
    assert np.max(np.abs(d_ref)) > 1e-8 * scale
    assert np.max(np.abs(d_fast - d_ref)) <= 2 * TOL * scale
