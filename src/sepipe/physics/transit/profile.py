"""Prescribed motion of a climber along the ribbon's unstretched material coordinate (docs/derivation.md, 9).

A :class:`Transit` is a trapezoidal speed profile s_c(t) (m), eq. (MC1): rest at ``start_m`` until
``depart_s``, constant acceleration a = speed / ramp over ``ramp_s`` to the cruise speed, cruise, constant
deceleration over ``ramp_s``, rest at ``end_m`` (ascending or descending). Several climbers are a list of
transits. SI units throughout (m, s).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Transit:
    """Trapezoidal trip of one climber along the unstretched coordinate s (eq. MC1).

    Parameters
    ----------
    start_m, end_m : unstretched material coordinates of departure and arrival (m); ``end_m < start_m`` is a
        descent; ``end_m == start_m`` is a climber parked at ``start_m`` for ever.
    speed_m_s : cruise speed ds/dt along the unstretched coordinate (m/s, > 0).
    ramp_s : duration of each of the acceleration and the deceleration phase (s, > 0).
    depart_s : time of departure (s, >= 0); the climber rests at ``start_m`` before.
    dwell_s : rest at ``end_m`` after arrival (s, >= 0); the transit is finished at :attr:`finish_s`
        (the climber stays at ``end_m`` afterwards too; ``finish_s`` is where a following trip may depart).

    Raises
    ------
    ValueError
        if a value is out of range, or if the trip is too short to reach the cruise speed with the given
        ramps (|end - start| < speed * ramp_s); the message names ``ramp_s``.
    """

    start_m: float
    end_m: float
    speed_m_s: float
    ramp_s: float
    depart_s: float = 0.0
    dwell_s: float = 0.0

    def __post_init__(self):
        for name in ("start_m", "end_m", "speed_m_s", "ramp_s", "depart_s", "dwell_s"):
            if not np.isfinite(getattr(self, name)):
                raise ValueError(f"{name}: must be a finite number (got {getattr(self, name)!r})")
        if self.speed_m_s <= 0.0:
            raise ValueError(f"speed_m_s: must be > 0 (got {self.speed_m_s:g})")
        if self.ramp_s <= 0.0:
            raise ValueError(f"ramp_s: must be > 0 (got {self.ramp_s:g}); an instantaneous start needs an "
                             "infinite drive force")
        if self.depart_s < 0.0 or self.dwell_s < 0.0:
            raise ValueError("depart_s, dwell_s: must be >= 0")
        if 0.0 < self.distance_m < self.speed_m_s * self.ramp_s:
            raise ValueError(
                f"ramp_s: a {self.distance_m / 1e3:g} km trip cannot reach {self.speed_m_s:g} m/s with "
                f"{self.ramp_s:g} s ramps (the two ramps cover speed * ramp_s = "
                f"{self.speed_m_s * self.ramp_s / 1e3:g} km); ramp_s must be <= "
                f"{self.distance_m / self.speed_m_s:g} s")

    # --- derived quantities -------------------------------------------------------------------------------
    @property
    def distance_m(self) -> float:
        """|end - start| (m)."""
        return abs(self.end_m - self.start_m)

    @property
    def direction(self) -> float:
        """+1 ascending, -1 descending, 0 parked."""
        return float(np.sign(self.end_m - self.start_m))

    @property
    def acceleration_m_s2(self) -> float:
        """Magnitude of the ramp acceleration a = speed / ramp_s (m/s^2)."""
        return self.speed_m_s / self.ramp_s if self.distance_m > 0 else 0.0

    @property
    def travel_s(self) -> float:
        """Duration of the motion, distance / speed + ramp_s (s); 0 for a parked climber."""
        return self.distance_m / self.speed_m_s + self.ramp_s if self.distance_m > 0 else 0.0

    @property
    def arrival_s(self) -> float:
        """Time of arrival at ``end_m``, depart_s + distance / speed + ramp_s (s)."""
        return self.depart_s + self.travel_s

    @property
    def finish_s(self) -> float:
        """arrival_s + dwell_s (s)."""
        return self.arrival_s + self.dwell_s

    def breakpoints(self) -> np.ndarray:
        """Times where the acceleration jumps: departure, end of ramp-up, start of ramp-down, arrival (s)."""
        if self.distance_m == 0.0:
            return np.empty(0)
        d, r, a = self.depart_s, self.ramp_s, self.arrival_s
        return np.unique([d, d + r, a - r, a])

    # --- the profile (eq. MC1), vectorised ----------------------------------------------------------------
    def _phases(self, t):
        t = np.asarray(t, dtype=float)
        tau = t - self.depart_s
        T, r, a = self.travel_s, self.ramp_s, self.acceleration_m_s2
        up = (tau >= 0.0) & (tau < r)
        cruise = (tau >= r) & (tau < T - r)
        down = (tau >= T - r) & (tau < T)
        after = tau >= T
        return tau, T, r, a, up, cruise, down, after

    def position(self, t):
        """s_c(t) (m), unstretched coordinate of the climber; continuous, monotone."""
        tau, T, r, a, up, cruise, down, after = self._phases(t)
        x = np.zeros_like(tau)
        if self.distance_m > 0:
            x = np.where(up, 0.5 * a * tau**2, x)
            x = np.where(cruise, 0.5 * self.speed_m_s * r + self.speed_m_s * (tau - r), x)
            x = np.where(down, self.distance_m - 0.5 * a * (T - tau) ** 2, x)
            x = np.where(after, self.distance_m, x)
        return self.start_m + self.direction * x

    def speed(self, t):
        """ds_c/dt (m/s): signed, trapezoidal in time."""
        tau, T, r, a, up, cruise, down, _ = self._phases(t)
        v = np.where(up, a * tau, 0.0)
        v = np.where(cruise, self.speed_m_s, v)
        v = np.where(down, a * (T - tau), v)
        return self.direction * v

    def acceleration(self, t):
        """d^2 s_c / dt^2 (m/s^2): +-a on the ramps, 0 otherwise (right-continuous at the breakpoints)."""
        _, _, _, a, up, _, down, _ = self._phases(t)
        return self.direction * np.where(up, a, np.where(down, -a, 0.0))

    def state(self, t: float) -> tuple[float, float, float]:
        """(position, speed, acceleration) at one time t (floats, m, m/s, m/s^2): the scalar fast path."""
        tau = float(t) - self.depart_s
        d = self.direction
        if d == 0.0 or tau < 0.0:
            return self.start_m, 0.0, 0.0
        T, r, a, v = self.travel_s, self.ramp_s, self.acceleration_m_s2, self.speed_m_s
        if tau < r:
            return self.start_m + d * 0.5 * a * tau * tau, d * a * tau, d * a
        if tau < T - r:
            return self.start_m + d * (0.5 * v * r + v * (tau - r)), d * v, 0.0
        if tau < T:
            u = T - tau
            return self.start_m + d * (self.distance_m - 0.5 * a * u * u), d * a * u, -d * a
        return self.end_m, 0.0, 0.0

    def time_at(self, s_m: float) -> float:
        """The time (s) at which the moving climber passes ``s_m`` (strictly between start and end)."""
        x = self.direction * (s_m - self.start_m)
        if not 0.0 < x < self.distance_m:
            raise ValueError(f"time_at: {s_m:g} m is not strictly between start and end of the transit")
        a, r, v, D = self.acceleration_m_s2, self.ramp_s, self.speed_m_s, self.distance_m
        x_r = 0.5 * v * r  # distance covered by one ramp
        if x <= x_r:
            tau = np.sqrt(2.0 * x / a)
        elif x <= D - x_r:
            tau = r + (x - x_r) / v
        else:
            tau = self.travel_s - np.sqrt(2.0 * (D - x) / a)
        return float(self.depart_s + tau)
