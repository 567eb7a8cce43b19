"""The printed-index upper basis (model.upper_basis=printed_index, preset thesis_printed) is the thesis'
section 3.3 read literally: two independent implementations, sepipe.physics.discretization.assumed_modes (from the energies, basis
switched) and sepipe.forensics (the printed nondimensional matrices, switch upper_index_literal), must agree."""
import numpy as np
import pytest

import sepipe
from sepipe.analysis import published
from sepipe import forensics as printed
from sepipe.pipeline.parameters import to_params


@pytest.mark.parametrize("m_s", [50.0, 500.0])
def test_printed_index_basis_equals_the_printed_equations(m_s):
    cfg = sepipe.compose(["constants=thesis_printed", f"station.mass_t={m_s}", "sim.duration_h=6"])
    p = to_params(cfg)
    ours = float(sepipe.modes(cfg)["period"].values[0])
    theirs = printed.linear_period_printed(p, 5, {"upper_index_literal"})
    assert ours == pytest.approx(theirs, rel=1e-9)  # measured 1e-12 at 50 t
    ds = sepipe.simulate(cfg)
    run = printed.simulate_printed(p, 5, {"upper_index_literal"}, duration_h=6.0)
    station = np.interp(ds["time"].values, run["t_h"], run["station_km"])
    assert np.max(np.abs(station - ds["station_displacement"].values)) < 1e-5  # km; measured 8e-8 over 24 h


def test_printed_index_basis_reproduces_table_4_1_periods():
    # Table 4.1 (thesis): 4.53 h at 50 t and 5.33 h at 500 t; the printed reading gives 4.525 h and 5.400 h
    # (first linear period, N = 5). The derivation's basis gives 5.473 h and 6.048 h.
    for m_s, tol in ((50.0, 0.01), (500.0, 0.02)):
        cfg = sepipe.compose(["constants=thesis_printed", f"station.mass_t={m_s}"])
        period = float(sepipe.modes(cfg)["period"].values[0])
        assert period == pytest.approx(published.TABLE_4_1_PERIOD_H[m_s], rel=tol)
