"""Continuum prediction of the delayed tension loop's growth (docs/derivation.md, 10, eqs. AC18-AC21): a wave
that bounces between the actuator and the station, reflected by the actuator with r(omega) and by the station
with R_s(omega), grows per round trip by |r R_s|.

Along the unstretched coordinate S the linearised ribbon is gamma A u_tt = (E A u_S)_S + O(Omega^2, mu / r^3)
terms, so waves travel at c = sqrt(E / gamma) and carry tension T = -+ Z v with Z = A sqrt(E gamma) (the
taper reflects nothing at frequencies well above the first modes', WKB). At the actuator the law (AC4, AC10) is
v = g L(i omega) T / Z with L = H F / (1 + i omega t_s): the sensor H = (1 + i omega tau / k)^-k, a low-pass F and
the servo lag t_s = m_res / C of a discretization (0 in the continuum). Then (AC18)

    r(omega) = (g L - 1) / (g L + 1),   |r| > 1  <=>  Re(g L) < 0,

for the anchor (velocity out of the ribbon's foot) and for the counterweight's winch, where the counterweight's
own mobility adds g L -> g L + Z_L / (i omega m_c) (the ribbon's end moves by the counterweight's motion minus
the paid-out tether). The station, a mass M between two ribbons of impedance Z_m, reflects (AC19)

    R_s(omega) = -i omega M / (2 Z_m + i omega M).

A mode at omega of the segment between the actuator and the station (round trip T_rt = 2 L_seg / c) grows at
(AC20)

    sigma(omega) = ln |r(omega) R_s(omega)| / T_rt,     sigma_max = max over omega.                       (AC21)

With only the sensor (F = 1, t_s = 0) |r| depends on omega tau alone, so sigma_max is independent of tau while
the band 1.66 < omega tau < 9.66 (k = 4) moves to higher frequency as 1 / tau. SI units, 1/s.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import design


@dataclass(frozen=True)
class Prediction:
    """sigma_max (1/s), the frequency omega (rad/s) where it is reached, |r| there, the round-trip time (s)."""

    growth_rate: float
    omega: float
    r_abs: float
    round_trip_s: float


def loop_response(omega, gain: float, delay_s: float, stages: int = 4, filter_s: float = 0.0,
                  servo_lag_s: float = 0.0):
    """g L(i omega) (-): gain x sensor x low-pass x servo lag, for ``omega`` (rad/s)."""
    s = 1j * np.asarray(omega, dtype=float)
    L = gain * (1.0 + s * delay_s / stages) ** (-stages) / (1.0 + s * servo_lag_s)
    if filter_s > 0:
        L = L / (1.0 + s * filter_s)
    return L


def actuator_reflection(omega, gain: float, delay_s: float, **kw):
    """r(omega) of (AC18) at an end of the ribbon without end mass (the anchor); ``kw`` as
    :func:`loop_response`."""
    gl = loop_response(omega, gain, delay_s, **kw)
    return (gl - 1.0) / (gl + 1.0)


def station_reflection(omega, p):
    """R_s(omega) of (AC19) for the station of ``p`` (a :class:`~sepipe.physics.params.Params`)."""
    Zm = design.area(p, p.L01) * np.sqrt(p.E * p.gamma)
    iwm = 1j * np.asarray(omega, dtype=float) * p.m_s
    return -iwm / (2.0 * Zm + iwm)


def predict(p, site: str, gain: float, delay_s: float, omegas=None, **kw) -> Prediction:
    """sigma_max of (AC21) for the ``site`` actuator of ``p`` at ``gain`` and sensor delay ``delay_s`` (s > 0),
    searched over ``omegas`` (rad/s; default 4000 points log-spaced over 0.05 .. 50 / tau)."""
    if delay_s <= 0:
        raise ValueError("delay_s: the prediction needs a delay > 0")
    om = np.geomspace(0.05 / delay_s, 50.0 / delay_s, 4000) if omegas is None else np.asarray(omegas, float)
    c = np.sqrt(p.E / p.gamma)
    gl = loop_response(om, gain, delay_s, **kw)
    if site == "anchor":
        seg = p.L01
    elif site == "counterweight":
        seg = p.L02
        ZL = design.area(p, p.L0) * np.sqrt(p.E * p.gamma)
        gl = gl + ZL / (1j * om * p.m_c)
    else:
        raise ValueError(f"site: anchor or counterweight (got {site!r})")
    r = (gl - 1.0) / (gl + 1.0)
    t_rt = 2.0 * seg / c
    sig = (np.log(np.abs(r)) + np.log(np.abs(station_reflection(om, p)))) / t_rt
    i = int(np.argmax(sig))
    return Prediction(growth_rate=float(sig[i]), omega=float(om[i]), r_abs=float(abs(r[i])), round_trip_s=t_rt)
