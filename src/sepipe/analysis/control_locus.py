"""The closed-loop modes of a controlled actuator (anchor or counterweight) against its gain (issue 11, item 3): a tidy table for the
report and the damping figure, from :func:`sepipe.physics.closed_loop.locus` on a case's model."""
from __future__ import annotations

import numpy as np
import pandas as pd

from ..physics import actuator, closed_loop
from ..physics.params import HOUR
from ..physics.statics import solve_equilibrium
from ..pipeline.api import build_model
from ..pipeline.compose import compose
from ..pipeline.control_run import feedback
from ..pipeline.schema import Actuator

GAINS = np.concatenate([[0.0], np.geomspace(1e-3, 10.0, 161)])


def locus_table(overrides: list[str], n_modes: int = 3, gains=GAINS) -> tuple[pd.DataFrame, float]:
    """Rows (gain, mode, period_h, damping, decay_rate_per_h) of the first ``n_modes`` branches, and the optimal
    gain (fastest first-mode decay), for the config composed from ``overrides`` (its control.actuator, which must
    not be none, control.centering_h and control.delay_s)."""
    cfg = compose(list(overrides))
    model = build_model(cfg)
    system = actuator.ActuatorSystem(model, feedback(cfg, 1.0), solve_equilibrium(model).q,
                                     site=Actuator(cfg.control.actuator).value)
    loc = closed_loop.locus(system, gains, n_modes)
    best, _ = closed_loop.optimal_gain(system)
    rows = [{"gain": g, "mode": k + 1, "period_h": loc.period[i, k] / HOUR, "damping": loc.damping[i, k],
             "decay_rate_per_h": loc.decay_rate[i, k] * HOUR}
            for i, g in enumerate(loc.gain) for k in range(loc.eigenvalue.shape[1])]
    return pd.DataFrame(rows), best
