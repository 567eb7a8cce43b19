"""The compiled right-hand side of the printed equation (forensics/printed_kernel.py) gives the Python one's
values bit for bit, so ``simulate_printed`` takes the same steps and returns the same run."""
from __future__ import annotations

import numpy as np
import pytest

from sepipe.forensics import switches
from sepipe.forensics.dynamics import simulate_printed
from sepipe.forensics.hypotheses import thesis_params
from sepipe.forensics.printed_kernel import compiled_rhs
from sepipe.forensics.transcription import assemble
from sepipe.physics.params import TONNE

SETS = [(), ("no_upper_gravity",), ("upper_index_literal", "m21_sign"), ("climber_inertia", "ks_me")]


@pytest.mark.parametrize("typos", SETS)
@pytest.mark.parametrize("n_modes", [3, 5])
def test_compiled_rhs_equals_python(typos, n_modes):
    p = thesis_params()
    if n_modes == 3:
        p = p.with_(m_e=2000.0)  # the climber's term
    sysm = assemble(p, n_modes, typos)
    n = sysm.n
    Minv = np.linalg.inv(sysm.M)
    MB, MK = Minv @ sysm.B, Minv @ sysm.K
    fun = compiled_rhs(sysm, MB, MK, Minv)
    assert fun is not None
    rng = np.random.default_rng(n_modes)
    for _ in range(2000):
        y = rng.normal(size=2 * n) * 10 ** rng.uniform(-6, -1)
        want = np.concatenate([y[n:], MB - MK @ y[:n] - Minv @ sysm.F(y[:n])])
        assert np.array_equal(fun(0.0, y), want)


def test_run_unchanged_by_the_compiled_rhs(monkeypatch):
    from sepipe.forensics import dynamics

    p = thesis_params().with_(m_s=100 * TONNE)
    fast = simulate_printed(p, 5, (), 6.0)
    monkeypatch.setattr(dynamics, "compiled_rhs", lambda *a: None)
    slow = simulate_printed(p, 5, (), 6.0)
    assert fast["nfev"] == slow["nfev"]
    assert np.array_equal(fast["q"], slow["q"])
