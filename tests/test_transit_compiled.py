"""The compiled transit path (numba kernel + CyRK) against the Python one (scipy's DOP853 on
:meth:`TransitSystem.evaluate`): same rows, same trajectories, drive and energy to the integrators' tolerance."""
import numpy as np
import pytest

import sepipe
from sepipe.physics.discretization import assumed_modes
from sepipe.physics.transit import climbers
from sepipe.physics.discretization import fem
from sepipe.physics.transit import kernels as transit_kernels
from sepipe.physics.transit import solve as transit_solve
from sepipe.physics.transit.profile import Transit
from sepipe.pipeline.parameters import to_params


@pytest.fixture(scope="module")
def params():
    return to_params(sepipe.compose(["constants=thesis"])).with_(m_e=0.0)


@pytest.mark.parametrize("basis, first", [("sine", 1), ("sine", 2), ("legendre", 1), ("legendre", 2),
                                          ("legendre_log", 1)])
def test_kernel_rows_are_the_python_rows(params, basis, first):
    p, N = params, 7
    rows = climbers.rows_for(assumed_modes.build(p, N, upper_first=first, basis=basis), basis)
    packed = transit_kernels.pack_rows(*rows.family, (p.R + p.L01 * (1 + p.eps0)) / p.R)
    worst = 0.0
    for s in np.linspace(0.0, p.L0, 61):
        seg = rows.segment(s)
        for ref, got in zip(rows.jet(s, seg), transit_kernels.jet(s, seg, *packed, p.L01, p.L02)):
            scale = np.max(np.abs(ref))
            assert scale > 0 or np.all(got == 0)  # j is zero on the clamped ground, j'' for the linear psi_1
            worst = max(worst, np.max(np.abs(ref - got)) / scale if scale > 0 else 0.0)
    assert worst < 1e-12  # measured 1.1e-13 (legendre), 0 (sine)


def _both(system, q0, duration_s, n_out):
    kw = dict(rtol=1e-10, atol_m=1e-5)
    return [transit_solve.simulate(system, q0, np.zeros_like(q0), duration_s, n_out, backend=b, **kw)
            for b in ("cyrk", "scipy")]


def test_compiled_equals_python_for_two_climbers_crossing_the_station(params):
    """Two 2 t climbers, one crossing the station upwards, one coming down from the upper ribbon (k = 2: the
    Woodbury update with a 2 x 2 capacitance)."""
    p = params
    ribbon = assumed_modes.build(p, 6, basis="legendre")
    up = Transit(p.L01 - 1.0e6, p.L01 + 1.0e6, 500 / 3.6, 300.0)
    down = Transit(p.L01 + 3.0e6, p.L01 + 0.5e6, 400 / 3.6, 300.0, depart_s=1800.0)
    system = climbers.TransitSystem(ribbon, climbers.rows_for(ribbon, "legendre"), [up, down], [2000.0, 2000.0])
    fast, slow = _both(system, np.zeros(ribbon.n), 8 * 3600.0, 97)
    assert "CyRK" in fast.integrator and "scipy" in slow.integrator
    scale = np.max(np.abs(slow.q))
    assert np.max(np.abs(fast.q - slow.q)) < 1e-6 * scale  # two DOP853 at rtol 1e-10: measured 2e-9
    for name in ("force", "power", "radius", "work", "energy"):
        a, b = getattr(fast, name), getattr(slow, name)
        assert np.max(np.abs(a - b)) < 1e-6 * np.max(np.abs(b)), name
    balance = fast.energy - fast.energy[0] - fast.work.sum(axis=0)
    assert np.max(np.abs(balance)) < 1e-8 * np.max(np.abs(fast.work))


def test_cyrk_on_a_fem_ribbon_is_refused(params):
    ribbon = fem.build(params, 20)
    system = climbers.TransitSystem(ribbon, climbers.rows_for(ribbon), [Transit(1e6, 2e6, 50.0, 60.0)], [100.0])
    with pytest.raises(ValueError, match="backend: cyrk needs"):
        transit_solve.simulate(system, np.zeros(ribbon.n), np.zeros(ribbon.n), 60.0, 3, backend="cyrk")
    run = transit_solve.simulate(system, np.zeros(ribbon.n), np.zeros(ribbon.n), 60.0, 3)  # auto: scipy
    assert "scipy" in run.integrator
