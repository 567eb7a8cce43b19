"""Continuum prediction of the delayed tension loop's growth (docs/derivation.md, 10, eqs. AC18-AC21): a wave
that bounces between the actuator and the far end of its segment grows per round trip by |r|.

Along the unstretched coordinate S the linearised ribbon is gamma A u_tt = (E A u_S)_S + O(Omega^2, mu / r^3)
terms, so waves travel at c = sqrt(E / gamma) and carry tension T = -+ Z v with Z = A sqrt(E gamma) (the
taper reflects nothing at frequencies well above the first modes', WKB). At the actuator the law (AC4, AC10) is
v = g L(i omega) T / Z with L = H F / (1 + i omega t_s): the sensor H = (1 + i omega tau / k)^-k, a low-pass F and
the servo lag t_s = m_res / C of a discretization (0 in the continuum). Then (AC18)

    r(omega) = (g L - 1) / (g L + 1),   |r| > 1  <=>  Re(g L) < 0,

for the anchor (velocity out of the ribbon's foot) and for the counterweight's winch, where the counterweight's
own mobility adds g L -> g L + Z_L / (i omega m_c) (the ribbon's end moves by the counterweight's motion minus
the paid-out tether). The far end of the segment (the station with the rest of the ribbon behind it) is
lossless, so it reflects with |R| = 1 and a phase phi(omega) (AC19): the station's mass alone would pass part
of the wave on, but the ribbon beyond returns it. A mode near omega then grows at (AC20)

    sigma(omega) = ln |r(omega)| / (T_rt + d phi / d omega),   T_rt = 2 L_seg / c,

largest where the far end stores the least energy (d phi / d omega -> 0, a station held still by the ribbon
beyond it, which some mode of the dense spectrum always comes close to at high frequency):

    sigma_max = max over omega of ln |r(omega)| / T_rt.                                                    (AC21)

With only the sensor (F = 1, t_s = 0) |r| depends on omega tau alone, so sigma_max is independent of tau while
the band 1.66 < omega tau < 9.66 (k = 4) moves to higher frequency as 1 / tau. At long delays (band periods of
tens of minutes) the far end's group delay no longer vanishes and the discrete modes grow more slowly than
(AC21). SI units, 1/s.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import design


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
    sig = np.log(np.abs(r)) / t_rt
    i = int(np.argmax(sig))
    return Prediction(growth_rate=float(sig[i]), omega=float(om[i]), r_abs=float(abs(r[i])), round_trip_s=t_rt)
