"""Issue 11, anchor actuator (docs/derivation.md, 10): closed-loop modes against an independent continuum
solver, passivity, the time-domain damping, the energy balance, and the pipeline's keys."""
import json
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.signal import find_peaks

import sepipe
from sepipe.physics.control import actuator as anchor
from sepipe.physics.discretization import assumed_modes
from sepipe.physics.control import closed_loop
from sepipe.physics.longitudinal.statics import solve_equilibrium
from sepipe.pipeline.parameters import to_params

INDEPENDENT = Path(__file__).parent / "independent"
REFERENCE = json.loads((INDEPENDENT / "anchor_eigen.json").read_text())


@pytest.fixture(scope="module")
def system():
    """Consistent preset, legendre_log N = 12 (first-mode eigenvalue converged to 1e-9 already at N = 8)."""
    p = to_params(sepipe.compose(["constants=consistent"]))
    model = assumed_modes.build(p, 12, basis="legendre_log")
    return anchor.AnchorSystem(model, anchor.Feedback("tension", 0.01, centering_s=86400.0),
                               solve_equilibrium(model).q)


def _first(system, gain, centering_s):
    system.fb = anchor.Feedback("tension", max(gain, 1e-9), centering_s=centering_s)
    system.set_gain(max(gain, 1e-9))
    gains = np.linspace(0.0, gain, 26) if gain > 0 else np.zeros(1)
    return closed_loop.locus(system, gains, 1).eigenvalue[-1, 0]


def test_static_compensation_is_the_continuum_k_b(system):
    assert system.static_rise == pytest.approx(REFERENCE["k_b"], rel=1e-8)  # measured 7e-14


@pytest.mark.parametrize("case", REFERENCE["cases"], ids=lambda c: f"g{c['gain']}-tc{c['centering_s']}")
def test_first_mode_matches_the_independent_continuum_solver(system, case):
    tc = case["centering_s"] if case["centering_s"] is not None else np.inf
    lam = _first(system, case["gain"], float(tc))
    ref = complex(case["lambda_re"], case["lambda_im"])
    assert abs(lam - ref) < 1e-6 * abs(ref)


def test_independent_solver_runs_live():
    """One case recomputed by the independent module (not only its stored JSON)."""
    sys.path.insert(0, str(INDEPENDENT))
    try:
        import anchor_eigen
    finally:
        sys.path.pop(0)
    ref = next(c for c in REFERENCE["cases"] if c["gain"] == 0.03)
    assert anchor_eigen.first_mode(0.03) == pytest.approx(complex(ref["lambda_re"], ref["lambda_im"]), rel=1e-9)


def test_every_mode_is_damped_at_every_gain(system):
    """The dashpot form only dissipates (AC4): no discrete mode grows, whatever the gain."""
    system.fb = anchor.Feedback("tension", 1.0, centering_s=86400.0)
    for g in (1e-3, 0.01, 0.1, 0.178, 1.0, 10.0):
        assert np.linalg.eigvals(system.state_matrix(g)).real.max() < 0.0, g


def test_optimal_gain_maximises_the_first_mode_decay(system):
    system.fb = anchor.Feedback("tension", 1.0, centering_s=86400.0)
    best, lam = closed_loop.optimal_gain(system)
    for g in (0.5 * best, 2.0 * best):
        assert -_first(system, g, 86400.0).real < -lam.real
    assert 0.05 < best < 1.0  # measured 0.178, where the first mode is critically damped (zeta 0.99998)


@pytest.fixture(scope="module")
def decay():
    """Gain 0.03, started in the closed-loop first mode (1 km at the station): 6 periods compiled, the first 2 h
    with scipy too.

    Small gains are stiff: the dashpot Z_0 / g against the foot's small effective mass gives a real eigenvalue
    of -4.8 1/s at g = 0.03 (-14 at g = 0.01, -0.8 at the optimum 0.178; N = 8), which bounds DOP853's step."""
    p = to_params(sepipe.compose(["constants=consistent"]))
    model = assumed_modes.build(p, 8, basis="legendre_log")
    eq = solve_equilibrium(model)
    sy = anchor.AnchorSystem(model, anchor.Feedback("tension", 0.03, centering_s=86400.0), eq.q)
    lam = _first(sy, 0.03, 86400.0)
    # the closed-loop first mode itself (real part of its eigenvector), scaled to a 1 km station oscillation
    w, V = np.linalg.eig(sy.state_matrix(0.03))
    v = V[:, np.argmin(np.abs(w - lam))]
    n1 = sy.n + 1
    dyn_row = np.concatenate([model.probes["station"], [1.0 - sy.static_station_shift()], np.zeros(n1)])
    x0 = np.concatenate([eq.q, [0.0], np.zeros(n1)]) + (v / (dyn_row @ v) * 1e3).real
    T1 = 2 * np.pi / abs(lam.imag)
    t = np.linspace(0.0, 6 * T1, 1201)
    runs = {"cyrk": anchor.simulate(sy, x0, t, rtol=1e-10, atol=1e-7)[0],
            "scipy": anchor.simulate(sy, x0, t[:84], rtol=1e-10, atol=1e-7, backend="scipy")[0]}
    return sy, lam, t, runs, eq.q


def test_log_decrement_matches_the_eigen_damping(decay):
    sy, lam, t, runs, q_eq = decay
    X = runs["cyrk"]
    # the station's oscillation about its equilibrium for the current anchor position (q is relative to b)
    station = sy.model.probes["station"] @ (X[:sy.n] - q_eq[:, None]) + (1.0 - sy.static_station_shift()) * X[sy.n]
    peaks = station[find_peaks(station)[0]]
    delta = np.log(peaks[:-1] / peaks[1:])
    zeta = delta / np.sqrt(4 * np.pi**2 + delta**2)
    assert peaks.size >= 5
    np.testing.assert_allclose(zeta, -lam.real / abs(lam), rtol=1e-3)  # measured 0.140106 +- 2e-6 vs 0.1401065


def test_energy_changes_by_the_anchor_work(decay):
    sy, _, _, runs, _ = decay
    X = runs["cyrk"]
    E = np.array([sy.energy(X[:-1, j]) for j in range(0, X.shape[1], 50)])
    W = X[-1, ::50]
    assert np.max(np.abs(E - E[0] - W)) < 1e-7 * np.max(np.abs(W))


def test_compiled_and_python_paths_agree(decay):
    _, _, _, runs, _ = decay
    b = runs["scipy"]
    a = runs["cyrk"][:, :b.shape[1]]
    assert np.max(np.abs(a - b)[:-1]) < 1e-6 * np.max(np.abs(a[:-1]))


@pytest.mark.parametrize("change, key", [
    (["control.actuator=counterweight", "control.delay_s=-1"], "control.delay_s"),
    (["control.actuator=anchor", "control.delay_s=4000"], "control.delay_s"),
    (["control.actuator=counterweight", "case=transit_speed", "control.delay_s=5"], "control.delay_s"),
    (["control.actuator=anchor", "control.gain=0"], "control.gain"),
    (["control.actuator=anchor", "control.max_rate_m_s=0"], "control.max_rate_m_s"),
    (["control.actuator=anchor", "control.max_stroke_km=0"], "control.max_stroke_km"),
])
def test_bad_control_input_names_the_key(change, key):
    with pytest.raises(ValueError, match=key.replace(".", r"\.")):
        sepipe.compose(["constants=consistent", *change])


def test_a_controlled_fem_run_is_refused_but_its_modes_are_not():
    """Issue 27: sepipe.modes takes a controlled FEM ribbon; a run with it is refused before any computation."""
    cfg = sepipe.compose(["constants=consistent", "control.actuator=anchor", "model.method=fem",
                          "model.n_elements=40"])
    with pytest.raises(ValueError, match=r"model\.method"):
        sepipe.simulate(cfg)
    assert sepipe.modes(cfg)["growth_rate"].max() < 0.0


def test_naming_the_actuator_gives_the_optimal_controller():
    cfg = sepipe.compose(["constants=consistent", "case=station_offset", "model.basis=legendre_log",
                          "model.n_modes=8", "sim.duration_h=6", "sim.output_step_min=10",
                          "control.actuator=anchor"])
    ds = sepipe.simulate(cfg)
    assert ds.attrs["control_gain_optimal"] == 1 and ds.attrs["control_gain"] == pytest.approx(0.178, abs=0.002)
    for name in ("anchor_displacement", "anchor_rate", "anchor_force", "anchor_power", "anchor_work",
                 "station_quasi_static"):
        assert name in ds and ds[name].dims == ("time",)
    assert ds.attrs["energy_balance_relative"] < 1e-8
    dyn = np.abs(ds.station_displacement - ds.station_quasi_static).values
    assert dyn[0] == pytest.approx(40.0, rel=1e-3) and dyn[-1] < 2.0  # 40 km start, below 2 km after 6 h
