"""Issue 11, the counterweight winch (docs/derivation.md, 10): closed-loop first mode, static compensation
and optimum against an independent continuum solver (tests/independent/counterweight_eigen.py, shooting and
Chebyshev collocation, written without access to this code)."""
import json
import sys
from pathlib import Path

import numpy as np
import pytest

import sepipe
from sepipe.physics.control import actuator
from sepipe.physics.discretization import assumed_modes
from sepipe.physics.control import closed_loop
from sepipe.physics.longitudinal.statics import solve_equilibrium
from sepipe.pipeline.parameters import to_params

INDEPENDENT = Path(__file__).parent / "independent"
REFERENCE = json.loads((INDEPENDENT / "counterweight_eigen.json").read_text())


@pytest.fixture(scope="module")
def system():
    """Consistent preset, legendre_log N = 12, the reference's centering time 86400 s."""
    p = to_params(sepipe.compose(["constants=consistent"]))
    model = assumed_modes.build(p, 12, basis="legendre_log")
    fb = actuator.Feedback("tension", 1.0, centering_s=86400.0)
    return actuator.ActuatorSystem(model, fb, solve_equilibrium(model).q, site="counterweight")


def test_impedance_and_static_compensation(system):
    assert system.Z == pytest.approx(REFERENCE["Z_L"], rel=1e-12)
    assert system.static_rise == pytest.approx(REFERENCE["k_c"], rel=1e-6)


def test_open_loop_periods(system):
    T = 2 * np.pi / closed_loop.open_loop(system, 3).imag / 3600.0
    np.testing.assert_allclose(T, REFERENCE["open_loop_periods_h"], rtol=1e-8)


@pytest.mark.parametrize("case", REFERENCE["cases"], ids=lambda c: f"g{c['gain']}")
def test_first_mode_matches_the_independent_continuum_solver(system, case):
    lam = closed_loop.locus(system, np.linspace(0.0, case["gain"], 61), 1).eigenvalue[-1, 0]
    ref = complex(case["lambda_re"], case["lambda_im"])
    assert abs(lam - ref) < 1e-6 * abs(ref)


def test_optimal_gain_matches(system):
    g, lam = closed_loop.optimal_gain(system)
    opt = REFERENCE["optimal"]
    assert g == pytest.approx(opt["gain"], rel=1e-3)  # the maximum is flat in g
    assert lam.real == pytest.approx(opt["lambda_re"], rel=1e-6)  # measured 2e-10: the decay rate is the target
    assert lam.imag == pytest.approx(opt["lambda_im"], rel=1e-5)  # measured 2.5e-6, from the 1.6e-5 in g


def test_independent_solver_runs_live():
    sys.path.insert(0, str(INDEPENDENT))
    try:
        import counterweight_eigen
    finally:
        sys.path.pop(0)
    ref = next(c for c in REFERENCE["cases"] if c["gain"] == 1)
    assert counterweight_eigen.first_mode(1.0) == pytest.approx(complex(ref["lambda_re"], ref["lambda_im"]), rel=1e-9)


def test_log_decrement_matches_the_eigen_damping():
    """Started in the closed-loop first mode (1 km at the station, g = 1, N = 8), the nonlinear run's station
    oscillation decays with the eigenvalue's damping ratio: zeta = 0.1152081 from the peaks against 0.11520813."""
    from scipy.signal import find_peaks

    p = to_params(sepipe.compose(["constants=consistent"]))
    model = assumed_modes.build(p, 8, basis="legendre_log")
    eq = solve_equilibrium(model)
    sy = actuator.ActuatorSystem(model, actuator.Feedback("tension", 1.0, centering_s=86400.0), eq.q,
                                 site="counterweight")
    lam = closed_loop.locus(sy, np.linspace(0.0, 1.0, 41), 1).eigenvalue[-1, 0]
    w, V = np.linalg.eig(sy.state_matrix(1.0))
    v = V[:, np.argmin(np.abs(w - lam))]
    n1 = sy.n + 1
    row = np.concatenate([model.probes["station"], [-sy.static_shift("station")], np.zeros(n1)])
    x0 = np.concatenate([eq.q, [0.0], np.zeros(n1)]) + (v / (row @ v) * 1e3).real
    t = np.linspace(0.0, 6 * 2 * np.pi / abs(lam.imag), 1201)
    X = actuator.simulate(sy, x0, t, rtol=1e-10, atol=1e-7)[0]
    station = model.probes["station"] @ (X[:sy.n] - eq.q[:, None]) - sy.static_shift("station") * X[sy.n]
    peaks = station[find_peaks(station)[0]]
    delta = np.log(peaks[:-1] / peaks[1:])
    zeta = delta / np.sqrt(4 * np.pi**2 + delta**2)
    assert peaks.size >= 5
    np.testing.assert_allclose(zeta, -lam.real / abs(lam), rtol=1e-3)  # measured 0.1152081 +- 2e-8
