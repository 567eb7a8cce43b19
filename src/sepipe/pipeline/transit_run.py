"""A run with climbers in transit (``climber.motion=transit``): :mod:`sepipe.physics.climbers` on the
configured discretization, as a dataset with the climbers' motion, drive, energy and the ribbon's stress.

Variables added to :func:`sepipe.pipeline.dataset.run_dataset`'s (thesis units): ``climber_position`` (km,
unstretched coordinate from the ground) and ``climber_speed`` (km/h) along (climber, time), ``drive_force``
(N, radial), ``drive_power`` (W), ``drive_work`` (J, cumulative), ``energy_change`` (J: ribbon and climbers,
rotating frame; it equals the summed drive work), ``max_stress`` (Pa, largest over the ribbon at each time),
``ribbon_stress`` (Pa) along (time, s: unstretched coordinate, km) and ``station_quasi_static`` (km: the
station's displacement in the equilibrium with the climbers held where they are at each time; the dynamic
part of the station's motion is ``station_displacement - station_quasi_static``).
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
    s_grid, stress_along = _stress_along(system, run.q, 2 * cfg.model.n_xi)
    ds = ds.assign({
        "climber_position": _var(("climber", "time"), run.position / KM, "km",
                                 "climber position, unstretched coordinate from the ground"),
        "climber_speed": _var(("climber", "time"), run.speed * 3.6, "km/h", "climber speed along the ribbon"),
        "drive_force": _var(("climber", "time"), run.force, "N", "radial drive (constraint) force on the climber"),
        "drive_power": _var(("climber", "time"), run.power, "W", "power of the drive"),
        "drive_work": _var(("climber", "time"), run.work, "J", "work of the drive since the start"),
        "max_stress": _var("time", stress.max(axis=0), "Pa", "largest ribbon stress"),
        "ribbon_stress": _var(("time", "s"), stress_along.T, "Pa", "ribbon stress E (eps0 + strain change)"),
        "station_quasi_static": _var("time", _quasi_static_station(system, run, eq.q) / KM, "km",
                                     "station displacement in equilibrium with the climbers held in place"),
    })
    ds = ds.assign_coords(s=("s", s_grid / KM, {"units": "km", "long_name": "unstretched coordinate from the ground"}))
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


def _stress_along(system: climbers.TransitSystem, q, n_points: int):
    """Stress E (eps0 + j'(s) . q) (Pa) at ``n_points`` unstretched coordinates s (m) from the ground to the
    counterweight, each evaluated inside its smooth piece: (s, (n_points, nt))."""
    p = system.model.params
    s = np.linspace(0.0, p.L0, n_points)
    slopes = np.array([system.rows.jet(x, system.rows.segment(x))[1] for x in s])
    return s, p.E * (p.eps0 + slopes @ q)


def _quasi_static_station(system: climbers.TransitSystem, run, q_start) -> np.ndarray:
    """The station's displacement (m) in the equilibrium with every climber held at its position of each sample
    (one Newton solve per distinct position, warm-started from the previous one)."""
    station = system.model.probes["station"]
    out, cache, q = np.empty(run.t.size), {}, q_start
    for j in range(run.t.size):
        key = tuple(np.round(run.position[:, j], 3))
        if key not in cache:
            q = solve_equilibrium(system.parked(run.position[:, j]), q0=q).q
            cache[key] = float(station @ q)
        out[j] = cache[key]
    return out
