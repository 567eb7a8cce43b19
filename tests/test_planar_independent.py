"""The planar transit (physics/planar/transit.py, compiled path) against an independent solver written without
access to this code: tests/independent/planar_transit_fem.py, cubic Hermite finite elements in x and y, its own
derivation of the climber's Lagrange equations (its mesh accuracy: 2.5 m in the station's along-track motion,
1.3e-4 in the climber's angular momentum).

Case: consistent preset, 200 t station, a 2 t climber from the ground to 10000 km at 500 km/h (10 min ramps),
30 h from the unloaded equilibrium at rest. Measured (legendre_log): N = 12: 10.2 m along-track at the station
(peak 46.8 km east), 5.1 m radial, 13.2 m at the counterweight, 9.2e-5 in H_c; N = 16: 6.9 / 2.3 / 7.5 m.
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

import sepipe
from sepipe.physics.transit import solve as transit_solve
from sepipe.physics.transit.climbers import rows_for
from sepipe.physics.planar.model import PlanarModel
from sepipe.physics.planar.transit import PlanarTransitSystem
from sepipe.physics.longitudinal.statics import solve_equilibrium
from sepipe.physics.transit.profile import Transit
from sepipe.pipeline.api import build_model

REF = json.loads((Path(__file__).parent / "independent" / "planar_transit_fem.json").read_text())


def test_planar_transit_matches_independent_fem():
    c = REF["case"]
    cfg = sepipe.compose(["constants=consistent", "model.basis=legendre_log", "model.n_modes=12"])
    m = build_model(cfg)
    assert abs(m.params.m_c / c["m_c_kg"] - 1) < 1e-12  # the same ribbon
    pm = PlanarModel(m)
    trip = Transit(c["climber_s_start_m"], c["climber_s_end_m"], c["climber_speed_m_s"], c["ramp_time_s"])
    system = PlanarTransitSystem(pm, rows_for(m, "legendre_log"), [trip], [c["climber_mass_kg"]])
    t_h = np.asarray(REF["t_h"])
    run = transit_solve.simulate(system, pm.embed(solve_equilibrium(m).q), np.zeros(pm.n), t_h[-1] * 3600.0,
                                 t_h.size, rtol=1e-10, atol_m=1e-5)
    st, cw = m.probes["station"], m.probes["counterweight"]
    y_s, x_s, y_c = st @ run.q[m.n:], st @ run.q[:m.n], cw @ run.q[m.n:]
    Hc = np.array([system.climber_angular_momentum(t, run.q[:, j], run.qdot[:, j], system.segments(t))[0]
                   for j, t in enumerate(run.t)])
    assert np.max(np.abs(y_s)) > 4e4  # the along-track swing is real: 46.8 km
    assert np.max(np.abs(y_s - REF["station_along_track_m"])) < 20.0
    assert np.max(np.abs(x_s - REF["station_radial_m"])) < 15.0
    assert np.max(np.abs(y_c - REF["counterweight_along_track_m"])) < 30.0
    assert np.max(np.abs(Hc - REF["climber_angular_momentum"])) < 3e-4 * np.max(np.abs(Hc))
