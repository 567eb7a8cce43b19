"""The printed equations (3.57)-(3.86) of :mod:`sepipe.forensics` against the energy-derived model.

With every typo switch off, the transcription must be the same system as :mod:`sepipe.physics.discretization.model` (the matrices
to round-off, the 24 h run and the first period to ~1e-6); each switch must change something.
"""
from __future__ import annotations

import numpy as np
import pytest

import sepipe
from sepipe.analysis import metrics
from sepipe import forensics as printed
from sepipe.physics.discretization import assumed_modes
from sepipe.physics.longitudinal.modal import linear_modes
from sepipe.physics.longitudinal.statics import solve_equilibrium
from sepipe.pipeline.parameters import to_params


@pytest.fixture(scope="module")
def p50():
    return to_params(sepipe.compose(["constants=thesis", "station.mass_t=50"]))


@pytest.fixture(scope="module")
def p_climber():
    return to_params(sepipe.compose(["constants=thesis", "station.mass_t=200", "climber.mass_kg=500"]))


@pytest.mark.parametrize("which", ["p50", "p_climber"])
def test_corrected_matrices_equal_model(which, request):
    # M_printed = M / m_s, B - K q - F(q) = Q(R q) / (m_s Omega^2 R), K + dF/dq = H / (m_s Omega^2)
    p = request.getfixturevalue(which)
    m = assumed_modes.build(p, 5)
    s = printed.assemble(p, 5)
    om2 = p.Omega**2
    assert np.allclose(s.M, m.M / p.m_s, rtol=0, atol=1e-13 * np.abs(s.M).max())
    q = np.random.default_rng(1).normal(size=10) * 1e-3
    Q = m.generalized_force(q * p.R) / (p.m_s * om2 * p.R)
    assert np.max(np.abs(s.residual(q) - Q)) < 1e-12 * np.max(np.abs(Q))
    H = m.stiffness(q * p.R) / (p.m_s * om2)
    assert np.max(np.abs(s.K + s.dF(q) - H)) < 1e-12 * np.max(np.abs(H))


def test_corrected_run_and_period_equal_model(p50):
    # same integrator (scipy DOP853) with tight tolerances on both sides: the station trajectories agree to
    # ~1e-8 relative; the first linear period to round-off
    cfg = sepipe.compose(["constants=thesis", "station.mass_t=50", "sim.backend=scipy", "sim.rtol=1e-12",
                          "sim.atol_m=1e-7", "sim.duration_h=12", "model.n_modes=5"])
    ds = sepipe.simulate(cfg)
    run = printed.simulate_printed(p50, 5, set(), duration_h=12, rtol=1e-12, atol_m=1e-7)
    x = ds["station_displacement"].values
    assert np.allclose(run["t_h"], ds["time"].values, rtol=0, atol=1e-12)
    assert np.max(np.abs(run["station_km"] - x)) < 1e-6 * np.max(np.abs(x))
    T_model = float(sepipe.modes(cfg)["period"].values[0])
    assert printed.linear_period_printed(p50, 5, set()) == pytest.approx(T_model, rel=1e-9)
    m = assumed_modes.build(p50, 5)
    mo = linear_modes(m, solve_equilibrium(m).q)
    assert printed.linear_periods_printed(p50, 5, set())[:3] == pytest.approx(mo.period[:3] / 3600, rel=1e-9)


def test_upper_index_literal_changes_the_result(p50):
    # the literal reading j = N+1..2N of the upper block stiffens the upper ribbon: shorter period, and
    # Table 4.1's 4.53 h at 50 t
    T0 = printed.linear_period_printed(p50, 5, set())
    T1 = printed.linear_period_printed(p50, 5, {"upper_index_literal"})
    assert T0 == pytest.approx(5.473, abs=2e-3)
    assert T1 == pytest.approx(4.525, abs=2e-3)
    run = printed.simulate_printed(p50, 5, {"upper_index_literal"}, duration_h=24)
    assert metrics.dominant_period(run["t_h"], run["station_km"]) == pytest.approx(4.53, abs=0.02)


@pytest.mark.parametrize("switch", sorted(set(printed.TYPOS) | set(printed.VARIANTS)))
def test_every_switch_changes_something(switch, p_climber):
    # climber present so that De_over_R and climber_inertia act; compare M, K, B and F(q)
    s0 = printed.assemble(p_climber, 5)
    s1 = printed.assemble(p_climber, 5, {switch})
    q = np.full(10, 1e-4)
    diff = max(np.abs(s1.M - s0.M).max(), np.abs(s1.K - s0.K).max(), np.abs(s1.B - s0.B).max(),
               np.abs(s1.F(q) - s0.F(q)).max())
    assert diff > 1e-8


def test_unknown_or_conflicting_switch_rejected(p50):
    with pytest.raises(ValueError, match="unknown"):
        printed.assemble(p50, 5, {"no_such_typo"})
    with pytest.raises(ValueError, match="alternatives"):
        printed.assemble(p50, 5, {"b1_xi1", "b1_xi1_zero"})


def test_m21_sign_typo_makes_the_system_flutter(p50):
    # the non-symmetric mass matrix of the printed 3.66 gives complex omega^2: no oscillation to measure
    assert printed.linearize(p50, 5, {"m21_sign"}).status == "flutter"
