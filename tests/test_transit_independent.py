"""Moving climber against an independent solver (issue "Moving climbers": an independent check).

The reference numbers come from ``tests/independent/transit_hermite.py``: a cubic-Hermite finite-element
solver written for this comparison by a helper with no access to sepipe's code, from the problem statement
alone (consistent preset, m_s = 200 t, a 10 t climber starting at rest at s = 20000 km, ramping in 600 s to
200 km/h towards 30000 km; 12 h from the static equilibrium with the climber parked at the start). Its
numbers (``transit_hermite_summary.json``, 40 + 40 elements) changed by under 0.5 m when the mesh was halved,
and its static station offset agrees with a strong-form shooting solution
(``transit_static_shooting.py``: -16933.086 m) to 0.04 m. A second independent solver (linear elements,
momentum form, 400 + 400 elements, written by another helper, not kept) gave -16044.16 m at 3 h and
-14691.63 m at 6 h: the two independent codes agree to 0.4 m.

sepipe's side: the ribbon in the Legendre basis (N = 14) with the moving climber of
:mod:`sepipe.physics.transit.climbers`. A smooth global basis cannot follow the kink of the displacement under the
point load, so its station response is converged to a few metres only: at 3 h the Legendre N = 14,
Legendre-in-ln-r N = 10 and N = 14 runs give -16046.1, -16047.5 and -16048.1 m (spread 2.0 m), at 6 h
-14690.6, -14686.2 and -14683.5 m (spread 7.1 m). The tolerances below are that spread with a margin.
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import sepipe
from sepipe.physics.discretization import assumed_modes
from sepipe.physics.transit import climbers
from sepipe.physics.transit import solve as transit_solve
from sepipe.physics.longitudinal.modal import linear_modes
from sepipe.physics.longitudinal.statics import solve_equilibrium
from sepipe.physics.transit.profile import Transit
from sepipe.pipeline.parameters import to_params

REF = json.loads((Path(__file__).parent / "independent" / "transit_hermite_summary.json").read_text())["results_fine"]
M_CLIMBER, S0, S1 = 1.0e4, 2.0e7, 3.0e7  # kg, m, m (unstretched coordinate)
N, BASIS = 14, "legendre"


@pytest.fixture(scope="module")
def params():
    return to_params(sepipe.compose(["constants=consistent"]))


def parked(params, s):
    return assumed_modes.build(params.with_(m_e=M_CLIMBER, d_e=s, climber_inertia=True), N, basis=BASIS)


def test_static_offsets_match_the_independent_solver(params):
    for s, key in ((S0, "static_station_u_s0"), (S1, "static_station_u_s1")):
        model = parked(params, s)
        station = model.probes["station"] @ solve_equilibrium(model).q
        # independent: -16933.05 / -4630.38 m; ours -16932.86 / -4630.35 (N = 14): 0.2 m of 16.9 km
        assert station == pytest.approx(REF[key], abs=1.0)


def test_periods_with_the_climber_match_the_independent_solver(params):
    model = parked(params, S0)
    period_h = linear_modes(model, solve_equilibrium(model).q, 3).period / 3600.0
    # measured agreement 1e-7, 1e-6, 5e-6 relative (the third mode is the least converged in both codes)
    np.testing.assert_allclose(period_h, REF["periods_h"], rtol=2e-5)


def test_transit_station_response_matches_the_independent_solver(params):
    ribbon = assumed_modes.build(params, N, basis=BASIS)
    model = parked(params, S0)
    q0 = solve_equilibrium(model).q
    transit = Transit(S0, S1, speed_m_s=200.0 / 3.6, ramp_s=600.0)
    system = climbers.TransitSystem(ribbon, climbers.rows_for(ribbon, BASIS), [transit], [M_CLIMBER])
    run = transit_solve.simulate(system, q0, np.zeros(ribbon.n), 6 * 3600.0, 37, rtol=1e-10, atol_m=1e-6)
    station = ribbon.probes["station"] @ run.q
    # 3 h and 6 h: independent -16044.53 / -14691.53 m, ours -16046.09 / -14690.56 m; the station swings by
    # about 5 km, so 10 m is 2e-3 of the dynamic response (the tolerance is our basis' spread, see above)
    assert station[18] == pytest.approx(REF["station_u_3h"], abs=10.0)
    assert station[36] == pytest.approx(REF["station_u_6h"], abs=10.0)
    # and the drive's work is the energy change in both codes (independent: 7.3e-12 of max |W|)
    mismatch = np.max(np.abs(run.energy - run.energy[0] - run.work.sum(0))) / np.max(np.abs(run.work))
    assert mismatch < 1e-8
