"""Beyond the thesis: the counterweight increment that balances a climber anywhere on the ribbon.

Thesis 4.6 balances a climber of mass m_e at altitude d_e with a counterweight increment from a rigid
force balance, eq. (4.5)-(4.6). In the elastic model the station is what must stay put: for a climber at
material coordinate d_e (lower ribbon, as the thesis, or upper ribbon, its suggested future work) the
static station shift is linear in m_e and in the counterweight increment, so the increment that brings the
station back to its climber-free equilibrium is

    Delta m_c / m_e = - (dS/dm_e) / (dS/dm_c),                                                  (E1)

with S the static station displacement (Newton solution of Q(q) = 0). Both derivatives are evaluated by
one static solve each (the response is linear to 1e-6 relative for a 1000 kg climber). Units: km, kg.
The figure of the table is :func:`sepipe.rendering.report.plots.plot_climber_balance`.
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from ..physics.design import counterweight_increment_ratio
from ..physics.params import KM, TONNE
from ..physics.longitudinal.statics import solve_equilibrium
from ..pipeline.api import build_model
from ..pipeline.compose import compose
from ..pipeline.parameters import to_params

PROBE_CLIMBER_KG = 1000.0
PROBE_COUNTERWEIGHT_KG = TONNE


def _station_km(cfg, params) -> float:
    model = build_model(cfg, params)
    return float(model.probes["station"] @ solve_equilibrium(model).q / KM)


def balance_table(overrides: list[str], positions_km) -> pd.DataFrame:
    """Delta m_c / m_e per climber position: elastic (E1), eq. 4.5 solved, eq. 4.6 as printed (-).

    ``overrides`` choose the preset and model (e.g. ``["constants=consistent", "model.n_modes=10"]``);
    ``positions_km`` are unstretched material coordinates d_e; the rigid formulas are evaluated at the
    climber's reference altitude (1 + eps0) d_e. Also returned: the station shift per tonne of climber (km/t).
    """
    cfg = compose(list(overrides) + ["case=baseline"])
    p0 = to_params(cfg)
    s0 = _station_km(cfg, p0)
    per_cw = (_station_km(cfg, p0.with_(m_c=p0.m_c + PROBE_COUNTERWEIGHT_KG)) - s0) / PROBE_COUNTERWEIGHT_KG
    rows = []
    for d in np.asarray(positions_km, float):
        climb = compose(list(overrides) + ["case=baseline", f"climber.mass_kg={PROBE_CLIMBER_KG}",
                                           f"climber.position_km={d}"])
        pc = to_params(climb)
        per_climber = (_station_km(climb, pc) - s0) / PROBE_CLIMBER_KG
        alt = pc.climber_radius - pc.R
        rows.append({"position_km": d, "altitude_km": alt / KM,
                     "on": "lower ribbon" if d * KM <= pc.L01 else "upper ribbon",
                     "station_shift_per_tonne_km": per_climber * TONNE,
                     "ratio_elastic": -per_climber / per_cw,
                     "ratio_eq_4_5": float(counterweight_increment_ratio(pc, alt)),
                     "ratio_eq_4_6_printed": float(counterweight_increment_ratio(pc, alt, printed=True))})
    return pd.DataFrame(rows)
