"""A run with climbers in transit (``climber.motion=transit``): :mod:`sepipe.physics.transit.climbers` on the
configured discretization, as a dataset with the climbers' motion, drive, energy and the ribbon's stress.

Variables added to :func:`sepipe.pipeline.dataset.run_dataset`'s (thesis units): ``climber_position`` (km,
unstretched coordinate from the ground) and ``climber_speed`` (km/h) along (climber, time), ``drive_force``
(N, radial), ``drive_power`` (W), ``drive_work`` (J, cumulative), ``energy_change`` (J: ribbon and climbers,
rotating frame; it equals the summed drive work), ``station_quasi_static`` (km: the station's displacement in
the equilibrium with the climbers held where they are at each time; the dynamic part of the station's motion
is ``station_displacement - station_quasi_static``), and at N_SNAPSHOTS times ``stress_time`` (h):
``ribbon_stress`` (Pa) along (stress_time, s: unstretched coordinate, km) and its maximum ``max_stress``. The
stress is the quasi-static part of a fine FEM ribbon plus this run's dynamic part
(:mod:`sepipe.physics.transit.stress`: a smooth basis cannot carry the tension jump at a climber).
Attributes: ``max_stress_Pa`` / ``min_stress_Pa`` (bounds over the run: the quasi-static extreme over the
snapshots and the fine elements, plus / minus the largest dynamic stress over every sample), ``design_stress_Pa``
(E eps0), ``stress_margin``, ``stress_exceeded`` and ``ribbon_slack`` (1 or 0: max above (1 + margin) E eps0,
min <= 0), ``energy_balance_relative`` (max |E - E0 - W| / max |W|).

With ``control.actuator`` = anchor | counterweight the climbers move on the controlled ribbon of
:mod:`sepipe.physics.control.controlled_transit` (the law answers the oscillation about the climbers' quasi-static
state); the run then also has the actuator's variables and attributes of :mod:`sepipe.pipeline.control_run`,
``station_quasi_static`` includes the static effect of the actuator's displacement, and W includes its work.
"""
from __future__ import annotations

import logging

import numpy as np
import xarray as xr
from omegaconf import DictConfig

from ..physics.transit import climbers
from ..physics.control import controlled_transit
from ..physics.discretization import fem
from ..physics.transit import solve as transit_solve
from ..physics.transit import stress as transit_stress
from ..physics.longitudinal.integrate import Trajectory
from ..physics.params import HOUR, KM
from ..physics.longitudinal.statics import solve_equilibrium
from .build import build_model, climber_masses
from .dataset import _var, cf_coordinate, run_dataset
from .parameters import to_params
from . import control_run
from .schema import Actuator, Basis, Initial, Method
from .stability import checked_modes
from .validation import transits

log = logging.getLogger(__name__)
FINE_ELEMENTS = 400  # per segment: the static FEM ribbon of the quasi-static stress (physics.transit_stress)
N_SNAPSHOTS = 41  # stress snapshots per run, evenly spaced in time


def simulate_transit(cfg: DictConfig) -> xr.Dataset:
    """The run of a validated ``cfg`` with ``climber.motion=transit``."""
    p = to_params(cfg)
    c, s = cfg.climber, cfg.sim
    model = build_model(cfg, p)  # the ribbon; the climbers move on it (to_params gives no static climber)
    basis = "sine" if Method(cfg.model.method) is Method.fem else Basis(cfg.model.basis).value
    moves = transits(cfg)
    system = climbers.TransitSystem(model, climbers.rows_for(model, basis), moves, climber_masses(cfg))
    eq = solve_equilibrium(model)
    if Initial(s.initial) is Initial.equilibrium:  # every climber parked at its start
        parked = build_model(cfg, p.with_(m_e=c.mass_kg * len(moves), d_e=c.start_km * KM, climber_inertia=True))
        q0 = solve_equilibrium(parked).q
    else:
        q0 = np.zeros(model.n)
    n_out = int(round(s.duration_h * 60.0 / s.output_step_min)) + 1
    controlled = Actuator(cfg.control.actuator) is not Actuator.none
    moving, x0 = system, q0
    if controlled:  # b appended to the coordinates (AC13)
        act, optimal = control_run.build_system(cfg, model, eq.q)
        moving = controlled_transit.ControlledTransit(act, system.rows, moves, system.m)
        x0 = np.append(q0, 0.0)
    run = transit_solve.simulate(moving, x0, np.zeros(x0.size), s.duration_h * HOUR, n_out, rtol=s.rtol,
                                 atol_m=s.atol_m, backend=s.backend)
    n = model.n
    traj = Trajectory(run.t, run.q[:n], run.qdot[:n], run.nfev, f"{run.integrator} (moving climbers)")
    energy = run.energy - run.energy[0]  # ribbon and climbers (MC10); its change is the drive work (MC11)
    work = run.work.sum(axis=0) + (run.extra_work.sum(axis=0) if controlled else 0.0)
    ds = run_dataset(cfg, model, eq, checked_modes(cfg, model, eq.q, cfg.model.n_linear_modes), traj, energy=run.energy)
    design = p.E * p.eps0
    q_qs = transit_stress.quasi_static(system, run.position, eq.q, t=run.t)  # interpolated between events
    fine = system if model.method == "fem" and model.n >= 2 * FINE_ELEMENTS else _fine(p, moves, system.m)
    s_grid = np.linspace(0.0, p.L0, 2 * cfg.model.n_xi)
    grid = fem.nodes(p, FINE_ELEMENTS)
    mids = 0.5 * (grid[1:] + grid[:-1])  # one point per fine element: every element strain is seen
    samples = np.unique(np.round(np.linspace(0, n_out - 1, N_SNAPSHOTS)).astype(int))
    st = transit_stress.stress(system, fine, run.position, run.q[:n], q_qs, np.concatenate([s_grid, mids]), samples)
    field = st["field"][:, :s_grid.size]
    top = float(st["quasi_static_max"].max() + st["dynamic_max"])  # bounds (Pa): quasi-static extreme + dynamic
    bottom = float(st["quasi_static_min"].min() - st["dynamic_max"])
    ds = ds.assign({
        "climber_position": _var(("climber", "time"), run.position / KM, "km",
                                 "climber position, unstretched coordinate from the ground"),
        "climber_speed": _var(("climber", "time"), run.speed * 3.6, "km/h", "climber speed along the ribbon"),
        "drive_force": _var(("climber", "time"), run.force, "N", "radial drive (constraint) force on the climber"),
        "drive_power": _var(("climber", "time"), run.power, "W", "power of the drive"),
        "drive_work": _var(("climber", "time"), run.work, "J", "work of the drive since the start"),
        "max_stress": _var("stress_time", field.max(axis=1), "Pa", "largest ribbon stress on the s grid"),
        "ribbon_stress": _var(("stress_time", "s"), field, "Pa",
                              "ribbon stress: quasi-static part (fine FEM) + dynamic part (this run)"),
        "station_quasi_static": _var("time", model.probes["station"] @ q_qs / KM, "km",
                                     "station displacement in equilibrium with the climbers held in place"),
    })
    if controlled:
        ds = _add_actuator(ds, moving, act, optimal, run, model.probes["station"] @ q_qs)
    ds = ds.assign_coords(  # CF: no _FillValue on coordinates, int32 integers (dataset.cf_coordinate)
        stress_time=cf_coordinate("stress_time", run.t[samples] / HOUR, {"units": "h",
                                                                          "long_name": "stress snapshot time"}),
        s=cf_coordinate("s", s_grid / KM, {"units": "km", "long_name": "unstretched coordinate from the ground"}))
    ds = ds.assign_coords(climber=cf_coordinate("climber", np.arange(1, len(moves) + 1),
                                                {"long_name": "climber number"}))
    exceeded = bool(top > (1.0 + s.stress_margin) * design)
    slack = bool(bottom <= 0.0)
    balance = float(np.max(np.abs(energy - work)) / max(np.max(np.abs(work)), 1.0))
    ds.attrs.update({
        "energy_drift_relative": balance,  # not conserved here: what is conserved is E - W
        "climber_motion": "transit", "climber_count": len(moves),
        "max_stress_Pa": top, "min_stress_Pa": bottom, "design_stress_Pa": float(design),
        "dynamic_stress_max_Pa": st["dynamic_max"], "stress_fine_elements": FINE_ELEMENTS,
        "stress_margin": float(s.stress_margin), "stress_exceeded": int(exceeded), "ribbon_slack": int(slack),
        "energy_balance_relative": balance,
    })
    if exceeded or slack:
        log.warning("%s: the ribbon %s (max stress %.3g Pa, design %.3g Pa)", cfg.name,
                    "goes slack" if slack else "exceeds the design stress by more than the margin",
                    top, design)
    return ds



def _add_actuator(ds, moving, act, optimal, run, station_qs):
    """The actuator's variables and attributes (:func:`sepipe.pipeline.control_run.add_actuator`) of a controlled
    transit ``run``; ``station_qs`` (m): the station's quasi-static displacement for b = 0."""
    n = act.model.n
    b, bdot = run.q[n], run.qdot[n]
    segs_at = [moving.segments(t) for t in run.t]
    FT = np.array([moving.actuator_force(t, run.q[:, j], run.qdot[:, j], segs_at[j]) for j, t in enumerate(run.t)])
    F, Ta = FT[:, 0], FT[:, 1]
    cmd, raw = np.array([moving.command(t, b[j], Ta[j]) for j, t in enumerate(run.t)]).T
    first, growth = control_run.first_mode(act)
    station_eq = station_qs + act.static_shift("station") * b
    return control_run.add_actuator(ds, act, optimal, first, growth, b, bdot, cmd, raw, F, Ta, run.extra_work[0],
                                    station_eq)


def _fine(p, moves, masses) -> climbers.TransitSystem:
    """The climbers on a FEM ribbon of FINE_ELEMENTS elements per segment (the quasi-static stress)."""
    ribbon = fem.build(p, FINE_ELEMENTS)  # p: a ribbon without a static climber
    return climbers.TransitSystem(ribbon, climbers.fem_rows(p, FINE_ELEMENTS), moves, masses)
