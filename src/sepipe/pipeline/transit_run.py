"""A run with climbers in transit (``climber.motion=transit``): :mod:`sepipe.physics.climbers` on the
configured discretization, as a dataset with the climbers' motion, drive, energy and the ribbon's stress.

Variables added to :func:`sepipe.pipeline.dataset.run_dataset`'s (thesis units): ``climber_position`` (km,
unstretched coordinate from the ground) and ``climber_speed`` (km/h) along (climber, time), ``drive_force``
(N, radial), ``drive_power`` (W), ``drive_work`` (J, cumulative), ``energy_change`` (J: ribbon and climbers,
rotating frame; it equals the summed drive work), ``max_stress`` (Pa, largest over the ribbon at each time).
Attributes: ``max_stress_Pa``, ``design_stress_Pa`` (E eps0), ``stress_margin``, ``stress_exceeded`` and
``ribbon_slack`` (1 or 0), ``energy_balance_relative`` (max |E - E0 - W| / max |W|).
"""
from __future__ import annotations

import logging

import numpy as np
import xarray as xr
from omegaconf import DictConfig

from ..physics import climbers, transit_solve
from ..physics.integrate import Trajectory
from ..physics.modal import linear_modes
from ..physics.params import HOUR, KM
from ..physics.statics import solve_equilibrium
from .dataset import _var, run_dataset
from .parameters import to_params
from .schema import Basis, Initial, Method
from .validation import transits

log = logging.getLogger(__name__)


def simulate_transit(cfg: DictConfig, build_model) -> xr.Dataset:
    """The run of a validated ``cfg`` with ``climber.motion=transit`` (``build_model``: cfg, Params -> Model)."""
    p = to_params(cfg)
    c, s = cfg.climber, cfg.sim
    model = build_model(cfg, p.with_(m_e=0.0))  # the ribbon; the climbers move on it
    basis = "sine" if Method(cfg.model.method) is Method.fem else Basis(cfg.model.basis).value
    moves = transits(cfg)
    system = climbers.TransitSystem(model, climbers.rows_for(model, basis), moves, [p.m_e] * len(moves))
    eq = solve_equilibrium(model)
    if Initial(s.initial) is Initial.equilibrium:  # every climber parked at its start
        parked = build_model(cfg, p.with_(m_e=p.m_e * len(moves), d_e=c.start_km * KM, climber_inertia=True))
        q0 = solve_equilibrium(parked).q
    else:
        q0 = np.zeros(model.n)
    n_out = int(round(s.duration_h * 60.0 / s.output_step_min)) + 1
    run = transit_solve.simulate(system, q0, np.zeros(model.n), s.duration_h * HOUR, n_out, rtol=s.rtol,
                                 atol_m=s.atol_m, backend=s.backend)
    traj = Trajectory(run.t, run.q, run.qdot, run.nfev, f"{run.integrator} (moving climbers)")
    energy = run.energy - run.energy[0]  # ribbon and climbers (MC10); its change is the drive work (MC11)
    work = run.work.sum(axis=0)
    ds = run_dataset(cfg, model, eq, linear_modes(model, eq.q, cfg.model.n_linear_modes), traj, energy=run.energy)
    stress = p.E * (p.eps0 + np.asarray(model.D @ run.q))  # at every elastic sample and time (Pa)
    design = p.E * p.eps0
    ds = ds.assign({
        "climber_position": _var(("climber", "time"), run.position / KM, "km",
                                 "climber position, unstretched coordinate from the ground"),
        "climber_speed": _var(("climber", "time"), run.speed * 3.6, "km/h", "climber speed along the ribbon"),
        "drive_force": _var(("climber", "time"), run.force, "N", "radial drive (constraint) force on the climber"),
        "drive_power": _var(("climber", "time"), run.power, "W", "power of the drive"),
        "drive_work": _var(("climber", "time"), run.work, "J", "work of the drive since the start"),
        "max_stress": _var("time", stress.max(axis=0), "Pa", "largest ribbon stress"),
    })
    ds = ds.assign_coords(climber=("climber", np.arange(1, len(moves) + 1), {"long_name": "climber number"}))
    exceeded = bool(stress.max() > (1.0 + s.stress_margin) * design)
    slack = bool(stress.min() <= 0.0)
    balance = float(np.max(np.abs(energy - work)) / max(np.max(np.abs(work)), 1.0))
    ds.attrs.update({
        "energy_drift_relative": balance,  # not conserved here: what is conserved is E - W
        "climber_motion": "transit", "climber_count": len(moves),
        "max_stress_Pa": float(stress.max()), "design_stress_Pa": float(design),
        "stress_margin": float(s.stress_margin), "stress_exceeded": int(exceeded), "ribbon_slack": int(slack),
        "energy_balance_relative": balance,
    })
    if exceeded or slack:
        log.warning("%s: the ribbon %s (max stress %.3g Pa, design %.3g Pa)", cfg.name,
                    "goes slack" if slack else "exceeds the design stress by more than the margin",
                    stress.max(), design)
    return ds
