"""The planar study's mode tables (rule compute_planar_modes): convergence of the planar periods in the
resolution, and the in-plane and out-of-plane periods against the station and counterweight masses (thesis 5.2).

Periods in hours; the labels of :mod:`sepipe.physics.planar.modes`. Every row is computed from a model composed
from the given overrides (the study's preset and its first case) plus the row's own setting.
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from ..physics.planar import modes as pmod
from ..physics.longitudinal.modal import linear_modes
from ..physics.params import HOUR
from ..physics.longitudinal.statics import solve_equilibrium
from ..pipeline.api import build_model
from ..pipeline.compose import compose

N_VALUES = (2, 3, 4, 5, 6, 7, 8, 10, 12, 16)  # legendre_log functions per segment
FEM_ELEMENTS = (50, 100, 200, 400, 800, 1600)  # elements per segment
N_MODES = 6  # in-plane and out-of-plane modes per row
STATION_MASSES_T = (0.0, 50.0, 200.0, 1000.0, 3000.0, 10000.0)
COUNTERWEIGHT_SCALES = (0.9, 0.95, 1.0, 1.1, 1.25, 1.5)
STUDY_MODEL = ["model.dynamics=planar", "climber.motion=static", "climber.mass_kg=0", "sim.initial=rest",
               "sim.after_arrival_h=null", "climber.start_at=null", "climber.end_at=null"]


def _modes(overrides: list[str]):
    cfg = compose(overrides)
    model = build_model(cfg)
    q = solve_equilibrium(model).q
    return model, q, pmod.planar_modes(model, q, N_MODES)


def convergence_table(overrides: list[str], n_values=N_VALUES, fem_elements=FEM_ELEMENTS) -> pd.DataFrame:
    """Rows (method, resolution, mode, label, plane, period_h): the planar modes of the case's ribbon for each
    legendre_log N and each FEM mesh, the longest N_MODES in-plane and N_MODES out-of-plane."""
    rows = []
    settings = [("legendre_log", n, ["model.method=assumed_modes", "model.basis=legendre_log", f"model.n_modes={n}"])
                for n in n_values]
    settings += [("fem", e, ["model.method=fem", f"model.n_elements={e}"]) for e in fem_elements]
    for method, res, extra in settings:
        _, _, mo = _modes(overrides + STUDY_MODEL + extra)
        rows += [{"method": method, "resolution": res, "mode": k + 1, "label": lab, "plane": pl,
                  "period_h": T / HOUR} for k, (lab, pl, T) in enumerate(zip(mo.label, mo.plane, mo.period))]
    return pd.DataFrame(rows)


def period_table(overrides: list[str], station_masses=STATION_MASSES_T,
                 counterweight_scales=COUNTERWEIGHT_SCALES) -> pd.DataFrame:
    """One row per (parameter, value) of station mass (t) and counterweight scale: the pendulum,
    out-of-plane pendulum, first lateral-overtone and first longitudinal in-plane periods, the rigid-body
    estimate (P9), the lateral period without Coriolis, and the first period of the longitudinal model (the
    thesis' radial-only ribbon), all in hours."""
    rows = []
    settings = [("station_mass_t", v, [f"station.mass_t={v}"]) for v in station_masses]
    settings += [("counterweight_scale", v, [f"counterweight.scale={v}"]) for v in counterweight_scales]
    for name, value, extra in settings:
        model, q, mo = _modes(overrides + STUDY_MODEL + extra)
        labels = list(mo.label)
        est = pmod.pendulum_estimates(model, q)
        lon = linear_modes(model, q, 1)
        lateral = [T for lab, T in zip(labels, mo.period) if lab == "lateral"]
        rows.append({
            "parameter": name, "value": value,
            "pendulum_period_h": mo.period[labels.index("pendulum")] / HOUR,
            "out_of_plane_pendulum_period_h": mo.period[labels.index("out_of_plane_pendulum")] / HOUR,
            "lateral_2_period_h": lateral[0] / HOUR if lateral else np.nan,
            "longitudinal_period_h": mo.period[labels.index("longitudinal")] / HOUR
            if "longitudinal" in labels else np.nan,
            "rigid_pendulum_period_h": est["rigid"] / HOUR,
            "lateral_no_coriolis_period_h": est["lateral_no_coriolis"] / HOUR,
            "longitudinal_model_period_h": lon.period[0] / HOUR,
            "counterweight_mass_t": model.params.m_c / 1e3,
        })
    return pd.DataFrame(rows)
