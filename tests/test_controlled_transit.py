"""Issue 11, item 4: climbers on a controlled ribbon (physics/control/controlled_transit.py, docs/derivation.md 10,
AC13-AC15): a parked climber against the actuator system with the climber as a point mass, the energy
balance, the compiled path against the Python one, and the pipeline's keys."""
import numpy as np
import pytest

import sepipe
from sepipe.physics.control import actuator
from sepipe.physics.discretization import assumed_modes
from sepipe.physics.transit import climbers
from sepipe.physics.transit import solve as transit_solve
from sepipe.physics.control.controlled_transit import ControlledTransit
from sepipe.physics.longitudinal.statics import solve_equilibrium
from sepipe.physics.transit.profile import Transit
from sepipe.pipeline.parameters import to_params

DAY = 86400.0


@pytest.fixture(scope="module")
def ribbon():
    p = to_params(sepipe.compose(["constants=consistent"]))
    model = assumed_modes.build(p, 6, basis="legendre_log")
    return p, model, solve_equilibrium(model).q, climbers.rows_for(model, "legendre_log")


def _feedback(gain):
    return actuator.Feedback("tension", gain, centering_s=DAY, max_stroke_m=1e5, max_rate_m_s=20.0)


@pytest.mark.parametrize("site, gain", [("anchor", 0.178), ("counterweight", 1.85)])
def test_a_parked_climber_is_the_actuator_with_a_point_mass(ribbon, site, gain):
    """A 3 t climber parked 2000 km up on the controlled ribbon, started 5 km off its equilibrium, against
    ActuatorSystem on the model with the climber as a fixed point mass (radial inertia): 3 h, rtol 1e-12 (the two
    paths differ by their integration error: 5.9 mm in b at rtol 1e-10, 0.42 mm at 1e-11, 0.057 mm at 1e-12)."""
    p, model, q_eq, rows = ribbon
    s_c, m_c = 2000e3, 3000.0
    act = actuator.ActuatorSystem(model, _feedback(gain), q_eq, site=site)
    sy = ControlledTransit(act, rows, [Transit(s_c, s_c, 100.0, 60.0)], [m_c])
    parked = sy.parked([s_c])
    q_p = solve_equilibrium(parked, q_eq).q
    kick = np.linalg.solve(parked.stiffness(q_p), parked.probes["station"])
    q0 = q_p + 5e3 * kick / (parked.probes["station"] @ kick)
    t = np.linspace(0.0, 3 * 3600.0, 37)
    run = transit_solve.simulate(sy, np.append(q0, 0.0), np.zeros(model.n + 1), t[-1], t.size, rtol=1e-12,
                                 atol_m=1e-8)
    # the same ribbon with the climber as a mass point; its equilibrium is the law's reference (F_0 = -T_ref),
    # and the controller keeps the compensation kappa it was designed with on the empty ribbon
    ref_sys = actuator.ActuatorSystem(parked, _feedback(gain), q_p, site=site)
    ref_sys.kappa = act.kappa
    x0 = np.concatenate([q0, [0.0], np.zeros(model.n + 1)])
    X = actuator.simulate(ref_sys, x0, t, rtol=1e-12, atol=1e-8)[0]
    np.testing.assert_allclose(run.q[-1], X[model.n], atol=1e-3 + 1e-6 * np.abs(X[model.n]).max())
    np.testing.assert_allclose(run.q[:-1], X[:model.n], atol=1e-3)


@pytest.fixture(scope="module")
def moving(ribbon):
    """A 2 t climber from the ground to 4000 km at 500 km/h (10-min ramps), 12 h, on each controlled ribbon:
    compiled, and the first 2 h with the Python right-hand side."""
    p, model, q_eq, rows = ribbon
    out = {}
    for site, gain in (("anchor", 0.178), ("counterweight", 1.85)):
        act = actuator.ActuatorSystem(model, _feedback(gain), q_eq, site=site)
        sy = ControlledTransit(act, rows, [Transit(0.0, 4000e3, 500 / 3.6, 600.0)], [2000.0])
        q0 = np.append(sy.parked_tension([0.0], q_eq)[1], 0.0)
        runs = {be: transit_solve.simulate(sy, q0, np.zeros(model.n + 1), dur, int(dur / 600) + 1, rtol=1e-10,
                                           atol_m=1e-4, backend=be)
                for be, dur in (("cyrk", 12 * 3600.0), ("scipy", 2 * 3600.0))}
        out[site] = sy, runs
    return out


@pytest.mark.parametrize("site", ["anchor", "counterweight"])
def test_energy_changes_by_the_drive_and_actuator_work(moving, site):
    _, runs = moving[site]
    for run in runs.values():
        W = run.work.sum(axis=0) + run.extra_work[0]
        assert np.max(np.abs(run.energy - run.energy[0] - W)) < 1e-8 * np.max(np.abs(W))  # measured <= 5e-11


@pytest.mark.parametrize("site", ["anchor", "counterweight"])
def test_compiled_and_python_paths_agree(moving, site):
    _, runs = moving[site]
    a, b = runs["cyrk"].q[:, :runs["scipy"].t.size], runs["scipy"].q
    assert np.abs(a - b).max() < 1e-3  # m; measured 3e-5 (N = 8)


def test_the_actuator_answers_the_oscillation_not_the_weight(moving):
    """The reference follows the climber's quasi-static tension: the anchor stays within a few km although
    the 2 t climber changes the foot's tension by about its weight (20 kN), which alone (kappa = 0.071 N/m)
    would pay out some 2.8e5 km."""
    sy, runs = moving["anchor"]
    assert sy.ref_dT[0].min() < -15e3
    assert np.abs(runs["cyrk"].q[-1]).max() < 5e3


def test_pipeline_run_and_keys():
    cfg = sepipe.compose(["constants=consistent", "case=control_transit", "model.n_modes=6",
                          "climber.end_km=3000", "sim.after_arrival_h=2", "control.actuator=anchor"])
    ds = sepipe.simulate(cfg)
    assert ds.attrs["control_actuator"] == "anchor" and ds.attrs["climber_motion"] == "transit"
    assert ds.attrs["energy_balance_relative"] < 1e-8
    for name in ("actuator_displacement", "actuator_rate", "actuator_power", "actuator_work", "drive_work",
                 "station_quasi_static", "climber_position"):
        assert name in ds
    with pytest.raises(ValueError, match=r"control\.delay_s"):
        sepipe.compose(["constants=consistent", "case=control_transit", "control.actuator=anchor",
                        "control.delay_s=5"])


def test_agrees_with_an_independent_finite_element_solver():
    """tests/independent/controlled_transit_hermite.py (cubic-Hermite FEM, 40 + 40 elements, the ground node a
    free dof with the same law; written without access to this code): a 2 t climber 0 -> 3000 km at 500 km/h,
    anchor at g = 0.1779, 6 h. Its own mesh study bounds it to about 3 m in b and the station. Measured with
    legendre_log N = 12: 5.9 m in b (peak 3883 m) and 2.1 m at the station (peak 11973 m)."""
    import json
    from pathlib import Path

    ref = json.loads((Path(__file__).parent / "independent" / "controlled_transit_hermite.json").read_text())
    ref = ref["results"]["samples"]
    p = to_params(sepipe.compose(["constants=consistent"]))
    model = assumed_modes.build(p, 12, basis="legendre_log")
    eq = solve_equilibrium(model)
    act = actuator.ActuatorSystem(model, actuator.Feedback("tension", 0.17793283232106274, centering_s=DAY), eq.q)
    sy = ControlledTransit(act, climbers.rows_for(model, "legendre_log"), [Transit(0.0, 3000e3, 500 / 3.6, 600.0)],
                           [2000.0])
    q0 = np.append(sy.parked_tension([0.0], eq.q)[1], 0.0)
    run = transit_solve.simulate(sy, q0, np.zeros(model.n + 1), 6 * 3600.0, 37, rtol=1e-10, atol_m=1e-4)
    b = run.q[-1]
    station = model.probes["station"] @ (run.q[:-1] - eq.q[:, None]) + b
    np.testing.assert_allclose(run.t, ref["t_s"])
    assert np.abs(b - np.array(ref["b_m"])).max() < 10.0
    assert np.abs(station - np.array(ref["station_m"])).max() < 6.0
