"""The size of a run's output, estimated from its config before anything is computed (issue 25, item 1).

A run holds, per output sample (every ``sim.output_step_min`` over ``sim.duration_h``), its generalized
coordinates ``q``, the displacement fields along ``xi`` (``lower_field``, ``upper_field``; a planar run also the
along-track ones), the station, counterweight and energy series, and per climber in transit its position,
speed and drive. Each is a float64. The estimate counts them (:func:`per_sample`) and is within about 10 % of
the file for every kind of run (tests/test_output_size.py); memory during the run is of the same order, a few
times the file at most. The parts that do not grow with time (modes, the transit's 41 stress snapshots)
are under a megabyte and not counted.
"""
from __future__ import annotations

import math

from omegaconf import DictConfig

from .schema import Actuator, Dynamics, Method, Motion

BYTES = 8  # float64
SERIES = 8  # station (4 series), counterweight, energy, time, climber probe: one float per sample each
PLANAR_SERIES = 8  # along-track and libration series, angular momentum, ...
CONTROL_SERIES = 8  # actuator stroke, rate, command, force, ...
CLIMBER_SERIES = 8  # per climber in transit: position, speed, drive force, power, work, ...


def samples(cfg: DictConfig) -> int:
    """Output samples of the run: ``duration_h * 60 / output_step_min + 1``."""
    return int(round(cfg.sim.duration_h * 60.0 / cfg.sim.output_step_min)) + 1


def per_sample(cfg: DictConfig) -> int:
    """Floats stored per output sample (see the module docstring)."""
    m = cfg.model
    planar = Dynamics(m.dynamics) is Dynamics.planar
    directions = (3 if m.out_of_plane else 2) if planar else 1
    per_segment = m.n_modes if Method(m.method) is Method.assumed_modes else m.n_elements
    n = directions * 2 * per_segment + (2 if planar else 1) * 2 * m.n_xi + SERIES
    if planar:
        n += PLANAR_SERIES
    if Actuator(cfg.control.actuator) is not Actuator.none:
        n += CONTROL_SERIES
    if Motion(cfg.climber.motion) is Motion.transit:
        n += CLIMBER_SERIES * int(cfg.climber.count)
    return n


def estimated_mb(cfg: DictConfig) -> float:
    """Estimated size of the run's output (MB, 1e6 bytes)."""
    return samples(cfg) * per_sample(cfg) * BYTES / 1e6


def check(cfg: DictConfig) -> None:
    """ValueError naming ``sim.output_step_min`` when the output would exceed ``sim.max_output_mb``."""
    s = cfg.sim
    mb = estimated_mb(cfg)
    if mb <= s.max_output_mb:
        return
    fits = math.floor(s.max_output_mb * 1e6 / (per_sample(cfg) * BYTES))  # samples within the limit
    step = suggested_step(s.duration_h * 60.0, s.duration_h * 60.0 / max(fits - 1, 1))
    raise ValueError(f"sim.output_step_min: {s.output_step_min:g} min over {s.duration_h:g} h gives "
                     f"{samples(cfg):,} samples, about {mb:,.0f} MB of output, over the limit sim.max_output_mb = "
                     f"{s.max_output_mb:g}; use a step of {step} min or more, dividing {s.duration_h * 60:g} "
                     "min, or raise sim.max_output_mb")


def divides(step: float, total_min: float) -> bool:
    """Whether ``step`` divides ``total_min`` (validation's test of ``sim.output_step_min``)."""
    steps = total_min / step
    return abs(steps - round(steps)) <= 1e-9 * max(steps, 1.0)


def suggested_step(total_min: float, least: float) -> str:
    """The smallest step of three significant digits, at least ``least``, that divides ``total_min`` (as
    validation requires: the least step itself seldom does), printed as a user would type it."""
    unit = 10.0 ** (math.floor(math.log10(least)) - 2)
    m = math.ceil(least / unit - 1e-9)
    for k in range(m, m + 10000):
        text = f"{float(f'{k * unit:.3g}'):g}"  # 1440, not 1.44e+03
        if divides(float(text), total_min):
            return text
    return repr(total_min / max(math.floor(total_min / least), 1))
