"""Issue 10, item 4: assumed modes (sine and Legendre families) and the FEM agree on a transit.

A 5 t climber at 500 km/h crosses the station (thesis preset, from 1500 km below to 500 km above it, 6 h).
Measured on the 12 h version of this trip (station peak 10.58 km, reference FEM 400 elements): the largest
difference of the station's displacement is 50 m (0.47 % of the peak) for Legendre N = 8, 22 m (0.21 %) for
N = 12 and 2.9 m (0.03 %) for N = 24, the same for legendre_log, and 67 / 22 / 5.8 m for FEM 50 / 100 / 200
elements (error ~ h^2). The sine family converges only like 1/N (1470 m at N = 10, 729 m at N = 20): its
functions all have zero slope at the station, so the kink the station's and the climber's point loads put
into the displacement is never represented (docs/derivation.md, 8).
"""
import numpy as np
import pytest

import sepipe
from sepipe.physics.discretization import assumed_modes
from sepipe.physics.transit import climbers
from sepipe.physics.discretization import fem
from sepipe.physics.transit import solve as transit_solve
from sepipe.physics.transit.profile import Transit
from sepipe.pipeline.parameters import to_params


@pytest.fixture(scope="module")
def stations():
    p = to_params(sepipe.compose(["constants=thesis"])).with_(m_e=0.0)
    trip = Transit(p.L01 - 1.5e6, p.L01 + 0.5e6, 500 / 3.6, 600.0)
    models = {"sine10": (assumed_modes.build(p, 10), "sine"), "sine20": (assumed_modes.build(p, 20), "sine"),
              "legendre12": (assumed_modes.build(p, 12, basis="legendre"), "legendre"),
              "legendre_log12": (assumed_modes.build(p, 12, basis="legendre_log"), "legendre_log"),
              "fem60": (fem.build(p, 60), "sine")}
    out = {}
    for name, (model, basis) in models.items():
        system = climbers.TransitSystem(model, climbers.rows_for(model, basis), [trip], [5000.0])
        run = transit_solve.simulate(system, np.zeros(model.n), np.zeros(model.n), 6 * 3600.0, 73, rtol=1e-10,
                                     atol_m=1e-5)
        out[name] = (np.asarray(model.probes["station"] @ run.q).ravel(), run.work[0, -1])
    return out


def test_legendre_bases_and_fem_agree(stations):
    ref, w_ref = stations["legendre_log12"]
    peak = np.max(np.abs(ref))
    assert peak > 5e3  # the climber moves the station by kilometres: the comparison is not of noise
    for name in ("legendre12", "fem60"):
        station, work = stations[name]
        assert np.max(np.abs(station - ref)) < 5e-3 * peak, name  # 0.5 %: see the module docstring
        assert abs(work / w_ref - 1) < 2e-3, name  # drive work (measured 2e-4 .. 8e-4 on the 12 h trip)


def test_sine_family_converges_to_the_same_answer(stations):
    ref = stations["legendre_log12"][0]
    err = {n: np.max(np.abs(stations[f"sine{n}"][0] - ref)) for n in (10, 20)}
    assert err[20] < 0.7 * err[10]  # about 1/N (measured 0.50 on the 12 h trip)
    assert err[20] < 0.1 * np.max(np.abs(ref))
