"""Runs and modes of ``model.dynamics=planar`` (:mod:`sepipe.physics.planar.model`, docs/derivation.md section 11).

A planar run has every variable of a longitudinal run (:func:`sepipe.pipeline.dataset.run_dataset`, the radial
part, same names) and, in thesis units:

* ``station_along_track``, ``counterweight_along_track`` (km, time): along-track (east) displacement;
  ``station_out_of_plane``, ``counterweight_out_of_plane`` (km) with ``model.out_of_plane=true``;
* ``libration_station``, ``libration_counterweight`` (deg, time): the angle of the chord from the anchor to
  the point against the local vertical at the anchor, atan2(Y, X - R), positive east (the rigid pendulum's
  angle of derivation eq. P9);
* ``along_track_lower_field``, ``along_track_upper_field`` (km, time x xi): along-track displacement of the
  lower and upper ribbon (absolute, not relative to the station);
* ``angular_momentum_change`` (kg m^2/s) of ribbon and climbers about the Earth's axis (P5) and
  ``anchor_torque`` (N m) = R F_y, the torque the anchor exerts (P14): d/dt of the first is the second;
* the planar modes: ``period`` (h), ``mode_label`` (also the coordinate ``label``), ``mode_plane``, ``kinetic_fraction`` (mode x component:
  radial, along_track, out_of_plane) and the shapes ``mode_shape_<component>_<lower|upper>`` (mode x xi);
* with ``climber.motion=transit``: ``climber_position``, ``climber_speed``, ``climber_radius``, ``drive_force`` (N, along the
  ribbon), ``drive_power``, ``drive_work``, ``climber_angular_momentum`` (kg m^2/s, climber x time) and
  ``station_quasi_static`` (km, radial, climbers held in place).

Attributes: ``dynamics``, ``out_of_plane``, ``pendulum_period_h``, ``out_of_plane_pendulum_period_h``,
``rigid_pendulum_period_h`` and ``lateral_no_coriolis_period_h`` (P9), ``energy_balance_relative``
(max |E - E0 - W| / max(|W|, kinetic scale)), ``angular_momentum_balance_relative`` (max |dH - int tau dt| /
max |int tau dt|, trapezoidal rule on the output grid); with a transit the residual libration after the last
arrival by modal projection (:func:`residual_libration`). The stress of a planar transit is not computed.
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
import xarray as xr
from omegaconf import DictConfig

from ..physics.transit import climbers
from ..physics.planar import modes as planar_modes
from ..physics.transit import solve as transit_solve
from ..physics.transit import stress as transit_stress
from ..physics.longitudinal.integrate import Trajectory
from ..physics.planar.model import PlanarModel
from ..physics.planar.solve import diagnostics, integrate_free
from ..physics.planar.transit import PlanarTransitSystem
from ..physics.params import HOUR, KM
from ..physics.longitudinal.statics import solve_equilibrium
from .build import build_model, climber_masses
from .build import initial_state as longitudinal_start
from .dataset import _var, cf_coordinate, run_dataset
from .parameters import to_params
from .schema import Basis, Initial, Method, Motion, Shape
from .validation import transits

COMPONENTS = ("radial", "along_track", "out_of_plane")
N_CHECK_POSITIONS = 9  # parked positions along a trip where the lateral stability is checked


def planar_modes_dataset(model, modes: planar_modes.PlanarModes) -> xr.Dataset:
    """Planar modes along ``mode`` (longest first) with labels, kinetic fractions and unit-peak shapes."""
    data = {
        "period": _var("mode", modes.period / HOUR, "h", "period of the linear mode (planar model)"),
        "mode_label": _var("mode", modes.label.astype(str), "1",
                           "character: pendulum, lateral, longitudinal, out_of_plane_pendulum, out_of_plane"),
        "mode_plane": _var("mode", modes.plane.astype(str), "1", "in: in the equatorial plane; out: out of it"),
        "kinetic_fraction": _var(("mode", "component"), modes.fraction, "1",
                                 "share of the mode's kinetic energy in each component"),
    }
    lower = np.einsum("xn,cnk->ckx", model.fields["lower"], modes.shapes)
    upper = np.einsum("xn,cnk->ckx", model.fields["upper"] + model.probes["station"][None, :], modes.shapes)
    peak = np.maximum(np.abs(lower).max(axis=(0, 2)), np.abs(upper).max(axis=(0, 2)))
    peak[peak == 0] = 1.0
    for c, name in enumerate(COMPONENTS):
        phase = "cos" if c != 1 else "sin"
        for seg, arr in (("lower", lower), ("upper", upper)):
            data[f"mode_shape_{name}_{seg}"] = _var(
                ("mode", "xi"), arr[c] / peak[:, None], "1",
                f"mode shape, {name.replace('_', '-')} displacement of the {seg} ribbon (times {phase} omega t)")
    return xr.Dataset(data, coords={
        "mode": cf_coordinate("mode", np.arange(1, modes.period.size + 1),
                              {"long_name": "mode number, longest period first"}),
        "label": ("mode", modes.label.astype(str), {"long_name": "character of the mode (= mode_label)"}),
        "component": ("component", list(COMPONENTS), {"long_name": "displacement component"}),
        "xi": cf_coordinate("xi", model.xi, {"units": "1", "long_name": "s / segment length"})})


def compute_modes(cfg: DictConfig, model, q_eq) -> planar_modes.PlanarModes:
    """The ``model.n_linear_modes`` longest in-plane and out-of-plane modes; instability is bad input, naming the
    key changed from the case that makes it so where there is one (:func:`sepipe.pipeline.diagnosis.explain`)."""
    try:
        return planar_modes.planar_modes(model, q_eq, cfg.model.n_linear_modes)
    except RuntimeError as exc:
        from .diagnosis import explain

        named = explain(cfg, exc)  # climber.mass_kg=1e9, not model.dynamics
        if named is not None:
            raise named from exc
        raise ValueError(f"model.dynamics: the planar equilibrium of this case is unstable ({exc}); check "
                         "station.mass_t, counterweight.scale and climber.mass_kg") from exc


def _static_shape(K, row):
    return spla.spsolve(sp.csc_matrix(K), row) if sp.issparse(K) else np.linalg.solve(K, row)


def initial_state(cfg: DictConfig, pm: PlanarModel, q_eq_x):
    """(q0, qdot0): the longitudinal start (rest / equilibrium, radial station offset) plus along-track and
    out-of-plane station offsets of ``sim.initial_along_track_km`` / ``initial_out_of_plane_km``, each in the
    static shape of a point load at the station (K_yy^-1 e_S, K_zz^-1 e_S of eq. P6)."""
    s = cfg.sim
    if s.initial_station_offset_km != 0.0 and Shape(s.initial_shape) is not Shape.static_load:
        raise ValueError("sim.initial_shape: a planar run offsets the station in the static_load shape "
                         f"(got {Shape(s.initial_shape).value})")
    qx0, _ = longitudinal_start(cfg, pm.base, q_eq_x, None)
    q0 = pm.embed(qx0)
    K = planar_modes.stiffness_blocks(pm.base, q_eq_x)
    station = pm.base.probes["station"]
    nb = pm.base.n
    for k, key, block in ((1, "initial_along_track_km", "yy"), (2, "initial_out_of_plane_km", "zz")):
        offset = float(s[key])
        if offset != 0.0:
            vec = _static_shape(K[block], station)
            q0[k * nb:(k + 1) * nb] = vec * offset * KM / (station @ vec)
    return q0, np.zeros(pm.n)


def check_lateral_stability(cfg: DictConfig, system: PlanarTransitSystem, base_eq) -> None:
    """A climber heavier than the tension below it leaves the ribbon there in compression, which has no
    lateral stiffness: ValueError naming ``climber.mass_kg`` if any parked position of the trip is unstable."""
    lo, hi = sorted((cfg.climber.start_km * KM, cfg.climber.end_km * KM))
    q_guess = base_eq
    for s in np.linspace(lo, hi, N_CHECK_POSITIONS):
        parked = system.parked([s] * system.m.size)
        eq = solve_equilibrium(parked.base, q0=q_guess)
        q_guess = eq.q
        lam = 1.0 + parked.params.eps0 + parked.base.D @ eq.q
        if np.min(lam) <= 1.0:
            raise ValueError(
                f"climber.mass_kg: {system.m.size} x {cfg.climber.mass_kg:g} kg parked at {s / KM:.0f} km puts "
                f"the ribbon in compression (strain {np.min(lam) - 1.0:.2e}): it has no lateral stiffness "
                "there; lighten the climber")


def simulate_planar(cfg: DictConfig) -> xr.Dataset:
    """The run of a validated ``cfg`` with ``model.dynamics=planar``."""
    p = to_params(cfg)
    s, c = cfg.sim, cfg.climber
    transit = Motion(c.motion) is Motion.transit
    base = build_model(cfg, p)  # with climbers in transit, to_params gives the ribbon no static climber
    pm = PlanarModel(base, out_of_plane=bool(cfg.model.out_of_plane))
    eq = solve_equilibrium(base)
    modes = compute_modes(cfg, base, eq.q)
    n_out = int(round(s.duration_h * 60.0 / s.output_step_min)) + 1
    if transit:
        basis = "sine" if Method(cfg.model.method) is Method.fem else Basis(cfg.model.basis).value
        moves = transits(cfg)
        system = PlanarTransitSystem(pm, climbers.rows_for(base, basis), moves, climber_masses(cfg))
        check_lateral_stability(cfg, system, eq.q)
        if Initial(s.initial) is Initial.equilibrium:
            parked = system.parked([tr.start_m for tr in moves])
            q0 = pm.embed(solve_equilibrium(parked.base).q)
        else:
            q0 = np.zeros(pm.n)
        run = transit_solve.simulate(system, q0, np.zeros(pm.n), s.duration_h * HOUR, n_out, rtol=s.rtol,
                                     atol_m=s.atol_m, backend=s.backend)
        q, qdot, t, energy, nfev = run.q, run.qdot, run.t, run.energy, run.nfev
        integrator = f"{run.integrator} (moving climbers)"
        segs = [system.segments(tt) for tt in t]
        H, F, Hc, kin = _integrals(run.integrator, pm, t, q, qdot, system, segs)
        work = run.work.sum(axis=0)

    else:
        q0, v0 = initial_state(cfg, pm, eq.q)
        traj = integrate_free(pm, q0, v0, s.duration_h * HOUR, n_out, rtol=s.rtol, atol_m=s.atol_m,
                              backend=s.backend)
        q, qdot, t, nfev, integrator = traj.q, traj.qdot, traj.t, traj.nfev, traj.integrator
        H, F, energy, kin = _integrals(integrator, pm, t, q, qdot)
        work = np.zeros(t.size)
    nb = base.n
    traj_x = Trajectory(t, q[:nb], qdot[:nb], nfev, integrator)
    ds = run_dataset(cfg, base, eq, None, traj_x, energy=energy)
    ds = ds.drop_vars(["q", "coord"])  # replaced by the planar coordinates below
    ds = ds.merge(planar_modes_dataset(base, modes))
    ds = ds.assign(_planar_variables(pm, q, t, H, F))
    ds = ds.assign_coords(coord=("coord", pm.coord_names, {"long_name": "generalized coordinate"}))
    ds["q"] = _var(("time", "coord"), q.T / KM, "km", "generalized coordinates [x; y(; z)]")
    if transit:
        ds = _add_climbers(ds, system, run, Hc, eq.q)
        ds.attrs.update(residual_libration(cfg, system, run))
    est = planar_modes.pendulum_estimates(base, eq.q)
    labels = list(modes.label)
    torque_int = np.concatenate([[0.0], np.cumsum(0.5 * np.diff(t) * (F[1:, 1] + F[:-1, 1]) * p.R)])
    dH = H - H[0]
    kin = max(float(np.max(kin)), 1.0)
    ds.attrs.update({
        "dynamics": "planar", "out_of_plane": int(pm.out_of_plane), "n_coordinates": int(pm.n),
        "pendulum_period_h": float(modes.period[labels.index("pendulum")] / HOUR),
        "out_of_plane_pendulum_period_h": float(modes.period[labels.index("out_of_plane_pendulum")] / HOUR),
        "rigid_pendulum_period_h": est["rigid"] / HOUR,
        "lateral_no_coriolis_period_h": est["lateral_no_coriolis"] / HOUR,
        "energy_balance_relative": float(np.max(np.abs(energy - energy[0] - work))
                                         / max(np.max(np.abs(work)), kin)),
        "angular_momentum_balance_relative": float(np.max(np.abs(dH - torque_int))
                                                   / max(np.max(np.abs(torque_int)), 1e-30)),
    })
    ds.attrs["energy_drift_relative"] = ds.attrs["energy_balance_relative"]
    return ds


def residual_libration(cfg: DictConfig, system: PlanarTransitSystem, run) -> dict:
    """The free libration a transit leaves: the state at the first sample after the last arrival projected on
    the in-plane modes of the ribbon with the climbers parked where they arrived
    (:func:`sepipe.physics.planar.modes.modal_amplitudes`). Attributes (degree):
    ``libration_residual_pendulum_deg`` / ``..._counterweight_deg``: the pendulum mode's libration amplitude at
    the station / counterweight; ``libration_residual_modes_deg``: the sum over the ``model.n_linear_modes``
    longest in-plane modes of their station libration amplitudes (a bound on the residual swing). NaN when the
    run ends before the arrival."""
    names = ("libration_residual_pendulum_deg", "libration_residual_pendulum_counterweight_deg",
             "libration_residual_modes_deg")
    finish = max(tr.finish_s for tr in system.transits)
    after = np.nonzero(run.t >= finish)[0]
    if not after.size:
        return {k: float("nan") for k in names}
    j = int(after[0])
    ends = [tr.end_m for tr in system.transits]
    parked = system.parked(ends).base
    q_end = solve_equilibrium(parked, q0=run.q[:parked.n, j]).q
    omega, c, phi = planar_modes.modal_amplitudes(parked, q_end, run.q[:, j], run.qdot[:, j],
                                                  cfg.model.n_linear_modes)
    p, nb = parked.params, parked.n
    arm_s = p.station_radius + parked.probes["station"] @ q_end - p.R
    arm_c = p.R + (1.0 + p.eps0) * p.L0 + parked.probes["counterweight"] @ q_end - p.R
    lib_s = 2.0 * np.abs(c) * np.abs(parked.probes["station"] @ phi[nb:]) / arm_s
    lib_c = 2.0 * np.abs(c) * np.abs(parked.probes["counterweight"] @ phi[nb:]) / arm_c
    mp = planar_modes.planar_modes(parked, q_end, cfg.model.n_linear_modes)
    w_pend = mp.omega[list(mp.label).index("pendulum")]
    k = int(np.argmin(np.abs(omega - w_pend)))
    return dict(zip(names, (float(np.degrees(lib_s[k])), float(np.degrees(lib_c[k])),
                            float(np.degrees(lib_s.sum())))))


def _planar_variables(pm: PlanarModel, q, t, H, F) -> dict:
    m, p = pm.base, pm.params
    nb = m.n
    st, cw = m.probes["station"], m.probes["counterweight"]
    X_s = p.station_radius + st @ q[:nb]
    X_c = p.R + (1.0 + p.eps0) * p.L0 + cw @ q[:nb]
    Y_s, Y_c = st @ q[nb:2 * nb], cw @ q[nb:2 * nb]
    out = {
        "station_along_track": _var("time", Y_s / KM, "km", "station along-track (east) displacement"),
        "counterweight_along_track": _var("time", Y_c / KM, "km", "counterweight along-track (east) displacement"),
        "libration_station": _var("time", np.degrees(np.arctan2(Y_s, X_s - p.R)), "degree",
                                  "libration angle of the station: chord from the anchor against the local "
                                  "vertical, positive east"),
        "libration_counterweight": _var("time", np.degrees(np.arctan2(Y_c, X_c - p.R)), "degree",
                                        "libration angle of the counterweight: chord from the anchor against "
                                        "the local vertical, positive east"),
        "along_track_lower_field": _var(("time", "xi"), (m.fields["lower"] @ q[nb:2 * nb]).T / KM, "km",
                                        "lower-ribbon along-track displacement along xi_1"),
        "along_track_upper_field": _var(("time", "xi"), ((m.fields["upper"] + st[None, :]) @ q[nb:2 * nb]).T / KM,
                                        "km", "upper-ribbon along-track displacement along xi_2 (absolute)"),
        "angular_momentum_change": _var("time", H - H[0], "kg m2 s-1",
                                        "angular momentum of ribbon and climbers about the Earth's axis minus "
                                        "its initial value (inertial frame)"),
        "anchor_torque": _var("time", p.R * F[:, 1], "N m", "torque of the anchor about the Earth's axis"),
    }
    if pm.out_of_plane:
        out["station_out_of_plane"] = _var("time", st @ q[2 * nb:] / KM, "km", "station out-of-plane (north) "
                                           "displacement")
        out["counterweight_out_of_plane"] = _var("time", cw @ q[2 * nb:] / KM, "km",
                                                 "counterweight out-of-plane (north) displacement")
    return out


def _integrals(integrator: str, pm: PlanarModel, t, q, qdot, system=None, segs=None):
    """H (T,), the anchor's force (T, 3), with a transit the climbers' H_c (k, T) (else the Jacobi integral (T,))
    and the kinetic energies (T,) at the samples: compiled (:func:`sepipe.physics.planar.solve.diagnostics`)
    after a compiled integration, else per sample from the Python methods (FEM, ``sim.backend=scipy``)."""
    if integrator.startswith("CyRK"):
        kin, E, H, Hc, F = diagnostics(pm, t, q, qdot, system, segs)
        return H, F, (E if system is None else Hc), kin
    cols = [(tt, q[:, j], qdot[:, j]) for j, tt in enumerate(t)]
    kin = np.array([pm.kinetic(v) for _, _, v in cols])
    if system is None:
        return (np.array([pm.angular_momentum(x, v) for _, x, v in cols]),
                np.array([pm.anchor_force(x, v) for _, x, v in cols]),
                np.array([pm.energy(x, v) for _, x, v in cols]), kin)
    return (np.array([system.angular_momentum(*c, g) for c, g in zip(cols, segs)]),
            np.array([system.anchor_force(*c, g) for c, g in zip(cols, segs)]),
            np.array([system.climber_angular_momentum(*c, g) for c, g in zip(cols, segs)]).T, kin)


def _add_climbers(ds, system: PlanarTransitSystem, run, Hc, q_eq) -> xr.Dataset:
    nb = system.model.base.n
    q_qs = transit_stress.quasi_static(system._lon, run.position, q_eq, t=run.t)
    ds = ds.assign({
        "climber_position": _var(("climber", "time"), run.position / KM, "km",
                                 "climber position, unstretched coordinate from the ground"),
        "climber_speed": _var(("climber", "time"), run.speed * 3.6, "km/h", "climber speed along the ribbon"),
        "climber_radius": _var(("climber", "time"), run.radius / KM, "km", "climber distance from the Earth's centre"),
        "drive_force": _var(("climber", "time"), run.force, "N", "drive force on the climber along the ribbon"),
        "drive_power": _var(("climber", "time"), run.power, "W", "power of the drive"),
        "drive_work": _var(("climber", "time"), run.work, "J", "work of the drive since the start"),
        "climber_angular_momentum": _var(("climber", "time"), Hc, "kg m2 s-1",
                                         "climber's angular momentum about the Earth's axis (inertial frame)"),
        "station_quasi_static": _var("time", system.model.base.probes["station"] @ q_qs[:nb] / KM, "km",
                                     "station radial displacement in equilibrium with the climbers held in place"),
    })
    ds = ds.assign_coords(climber=cf_coordinate("climber", np.arange(1, system.m.size + 1),
                                                 {"long_name": "climber number"}))
    ds.attrs.update({"climber_motion": "transit", "climber_count": int(system.m.size)})
    return ds
