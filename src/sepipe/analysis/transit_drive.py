"""The drive, the energy balance and the Coriolis estimate over all transit runs, as plain records for the
section "Moving climbers (thesis 5.2)" of ``report/STUDIES.md`` (:mod:`sepipe.rendering.report.transit` words
them; the per-case records are :mod:`.transit_verdicts`'). Thesis units: kN, kW, GJ, kg, km/h; the Coriolis
force in N.
"""
from __future__ import annotations

from dataclasses import dataclass

import pandas as pd

from .catalog_rows import case_rows
from .transit_verdicts import reference

__all__ = ["CoriolisLimit", "DriveSummary", "EnergyBalance", "coriolis_limit", "drive", "energy"]


@dataclass(frozen=True)
class DriveSummary:
    """The drive over all transit runs: the reference trip's force, power and work, per kg, the work's spread over
    the speed sweep (% of the largest |work|) and its power range (``reference``: a dict of these, None without
    the reference trip); the largest force and power over the ``n`` runs and their climbers; ``rows``: (case,
    runs, largest force kN, largest power kW, least work GJ, most work GJ)."""
    reference: dict | None
    n: int
    force_max: float
    force_max_mass: float
    power_max: float
    power_max_mass: float
    power_max_speed: float
    rows: tuple


def drive(runs: pd.DataFrame) -> DriveSummary:
    """From the transit runs (any of the cases; at least one run)."""
    ref, fields = reference(runs), None
    if ref is not None:
        sweep = case_rows(runs, "transit_speed", "climber_speed_km_h")
        work = sweep["drive_work_GJ"]
        fields = dict(mass_kg=ref["climber_mass_kg"], speed_kmh=ref["climber_speed_km_h"],
                      force_kn=ref["drive_peak_force_kN"],
                      force_per_kg=1e3 * ref["drive_peak_force_kN"] / ref["climber_mass_kg"],
                      power_kw=ref["drive_peak_power_kW"], work_gj=ref["drive_work_GJ"],
                      work_mj_per_kg=1e3 * ref["drive_work_GJ"] / ref["climber_mass_kg"],
                      work_spread_pct=100.0 * (work.max() - work.min()) / work.abs().max(),
                      power_lo=sweep["drive_peak_power_kW"].iloc[0], power_hi=sweep["drive_peak_power_kW"].iloc[-1])
    f, p = runs.loc[runs["drive_peak_force_kN"].idxmax()], runs.loc[runs["drive_peak_power_kW"].idxmax()]
    rows = tuple((case, len(g), g["drive_peak_force_kN"].max(), g["drive_peak_power_kW"].max(),
                  g["drive_work_GJ"].min(), g["drive_work_GJ"].max()) for case, g in runs.groupby("case", sort=False))
    return DriveSummary(reference=fields, n=len(runs), force_max=f["drive_peak_force_kN"],
                        force_max_mass=f["climber_mass_kg"], power_max=p["drive_peak_power_kW"],
                        power_max_mass=p["climber_mass_kg"], power_max_speed=p["climber_speed_km_h"], rows=rows)


@dataclass(frozen=True)
class EnergyBalance:
    """The worst energy balance max |E - E0 - W| / max |W| over the ``n`` transit runs."""
    drift_max: float
    n: int


def energy(runs: pd.DataFrame) -> EnergyBalance:
    return EnergyBalance(drift_max=runs["energy_drift_relative"].max(), n=len(runs))


@dataclass(frozen=True)
class CoriolisLimit:
    """The Coriolis force 2 m Omega v on the reference climber (else the first run's; N) against its drive's peak
    radial force (kN)."""
    mass_kg: float
    speed_kmh: float
    coriolis_n: float
    force_kn: float
    coriolis_ratio: float


def coriolis_limit(runs: pd.DataFrame, omega: float) -> CoriolisLimit | None:
    """``omega``: the spin rate (rad/s); None without a transit run."""
    ref = reference(runs)
    row = ref if ref is not None else (runs.iloc[0] if len(runs) else None)
    if row is None:
        return None
    coriolis = 2.0 * row["climber_mass_kg"] * omega * row["climber_speed_km_h"] / 3.6  # N; km/h -> m/s
    return CoriolisLimit(mass_kg=row["climber_mass_kg"], speed_kmh=row["climber_speed_km_h"], coriolis_n=coriolis,
                         force_kn=row["drive_peak_force_kN"],
                         coriolis_ratio=coriolis / (1e3 * row["drive_peak_force_kN"]))
