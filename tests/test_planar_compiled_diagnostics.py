"""The compiled per-sample integrals of a planar run (physics/planar_solve.diagnostics, planar_integrals.diagnostics)
against the Python methods they replace in pipeline/planar_run.py: PlanarModel's and PlanarTransitSystem's
kinetic, energy, angular_momentum, climber_angular_momentum and anchor_force, on short climbs of two climbers
(one crossing the station's kink) and on a free swing, in-plane and with the out-of-plane field.

Tolerance: 1e-12 of each quantity's scale (the largest magnitude over the run; for the anchor's force the
largest single term, the weight of the ribbon's mass points, since its components are small sums of cancelling
terms). Measured: kinetic energy, Jacobi integral and angular momentum bit-identical (the kernel sums in numpy's
pairwise order, multiplies the rows as numpy does and takes the free ribbon's accelerations from its Cholesky
solve), the climbers' angular momenta to 1.2e-16, the force to 1e-19 of the weight."""
from __future__ import annotations

import numpy as np
import pytest

import sepipe
from sepipe.physics.transit import solve as transit_solve
from sepipe.physics.transit.climbers import rows_for
from sepipe.physics.params import HOUR, KM
from sepipe.physics.planar.model import PlanarModel
from sepipe.physics.planar.solve import diagnostics, integrate_free
from sepipe.physics.planar.transit import PlanarTransitSystem
from sepipe.physics.longitudinal.statics import solve_equilibrium
from sepipe.physics.transit.profile import Transit
from sepipe.pipeline.api import build_model
from sepipe.pipeline.parameters import to_params

TOL = 1e-12


def _check(got, want, scale=None):
    got, want = np.asarray(got), np.asarray(want)
    scale = np.max(np.abs(want)) if scale is None else scale
    assert np.max(np.abs(got - want)) <= TOL * scale


def _weight(pm):
    m, p = pm.base, pm.params
    return float(np.sum(m.w * p.mu / m.r0**2))


@pytest.mark.parametrize("basis, n_modes, k", [("legendre_log", 4, 2), ("legendre_log", 7, 1), ("sine", 5, 2)])
@pytest.mark.parametrize("out_of_plane", [False, True])
def test_transit_diagnostics_equal_python(basis, n_modes, k, out_of_plane):
    cfg = sepipe.compose(["constants=consistent", f"model.basis={basis}", f"model.n_modes={n_modes}"])
    m = build_model(cfg, to_params(cfg).with_(m_e=0.0))
    pm = PlanarModel(m, out_of_plane=out_of_plane)
    trips = [Transit(33500 * KM, 36000 * KM, 1000 / 3.6, 600.0),  # crosses the station (a kink)
             Transit(20000 * KM, 15000 * KM, 800 / 3.6, 600.0, depart_s=1800.0)]
    system = PlanarTransitSystem(pm, rows_for(m, basis), trips[:k], [2000.0, 5000.0][:k])
    q0 = pm.embed(solve_equilibrium(m).q)
    if out_of_plane:
        q0[2 * m.n:] = 1e3 * m.probes["station"] / (m.probes["station"] @ m.probes["station"])
    run = transit_solve.simulate(system, q0, np.zeros(pm.n), 4 * HOUR, 49, rtol=1e-9, atol_m=1e-4)
    segs = [system.segments(t) for t in run.t]
    assert {s[0] for s in segs} == {0, 1}  # both pieces sampled
    kin, E, H, Hc, F = diagnostics(pm, run.t, run.q, run.qdot, system, segs)
    args = [(t, run.q[:, j], run.qdot[:, j], segs[j]) for j, t in enumerate(run.t)]
    _check(kin, [pm.kinetic(a[2]) for a in args])
    _check(E, [system.energy(*a) for a in args])
    _check(E, run.energy)  # the interval path's energies (CyrkPlanar.outputs) are the same
    _check(H, [system.angular_momentum(*a) for a in args])
    _check(Hc, np.array([system.climber_angular_momentum(*a) for a in args]).T)
    _check(F, [system.anchor_force(*a) for a in args], _weight(pm))
    assert np.max(np.abs(F[:, 1])) > 1e3 * TOL * _weight(pm)  # the torque's force is resolved


@pytest.mark.parametrize("out_of_plane", [False, True])
def test_free_diagnostics_equal_python(out_of_plane):
    cfg = sepipe.compose(["constants=consistent", "model.basis=legendre_log", "model.n_modes=4"])
    m = build_model(cfg)
    pm = PlanarModel(m, out_of_plane=out_of_plane)
    q0 = pm.embed(solve_equilibrium(m).q) + np.random.default_rng(3).normal(size=pm.n) * 1e3
    traj = integrate_free(pm, q0, np.zeros(pm.n), 6 * HOUR, 37)
    kin, E, H, Hc, F = diagnostics(pm, traj.t, traj.q, traj.qdot)
    assert Hc.shape == (0, traj.t.size)
    cols = list(zip(traj.q.T, traj.qdot.T))
    _check(kin, [pm.kinetic(v) for _, v in cols])
    _check(E, [pm.energy(q, v) for q, v in cols])
    _check(H, [pm.angular_momentum(q, v) for q, v in cols])
    _check(F, [pm.anchor_force(q, v) for q, v in cols], _weight(pm))
