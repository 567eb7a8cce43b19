"""Snakemake rule plot_transit: the moving-climber study's figures for report/STUDIES.md (PNG).

Inputs: ``metrics``, the per-case run tables of the transit cases (rule extract_metrics; the run files are
opened from their ``path`` column). Outputs: ``timeline`` (the transit_speed runs), ``amplitude`` (peak and
residual oscillation of every case present) and ``stress`` (the heaviest transit_mass run without a slack or
stress flag, else any transit run). A missing case leaves its part of a figure empty; it does not fail.
"""
import logging

import pandas as pd
import xarray as xr

from sepipe.analysis.catalog import read_tables
from sepipe.rendering.style import placeholder
from sepipe.rendering.transit_figures import plot_amplitudes, plot_stress, plot_timeline


def stress_run(cat: pd.DataFrame):
    """Row of the heaviest transit_mass run with neither flag, else the first transit run; None if none."""
    mass = cat[cat["case"] == "transit_mass"]
    if not mass.empty:
        calm = mass[(mass["ribbon_slack"] == 0) & (mass["stress_exceeded"] == 0)]
        if not calm.empty:
            return calm.loc[calm["climber_mass_kg"].idxmax()]
    transit = cat[cat["case"].astype(str).str.startswith("transit_")]
    return transit.iloc[0] if not transit.empty else None


def main(metrics, timeline, amplitude, stress) -> None:
    cat = read_tables(metrics)
    speed = cat[cat["case"] == "transit_speed"]
    if speed.empty:
        placeholder(timeline, "not computed: case transit_speed is not in the catalog")
    else:
        speed = speed.sort_values("climber_speed_km_h")
        plot_timeline([xr.load_dataset(p, engine="netcdf4") for p in speed["path"]],
                      [f"{v:g} km/h" for v in speed["climber_speed_km_h"]], timeline)
    logging.info("timeline: %d transit_speed runs -> %s", len(speed), timeline)
    plot_amplitudes(cat, amplitude)
    logging.info("amplitudes: cases %s -> %s", sorted(cat["case"].unique()), amplitude)
    row = stress_run(cat)
    if row is None:
        placeholder(stress, "not computed: no transit run in the catalog")
    else:
        plot_stress(xr.load_dataset(row["path"], engine="netcdf4"), stress)
    logging.info("stress: %s -> %s", None if row is None else row["path"], stress)


sm = snakemake  # noqa: F821  (injected by Snakemake)
logging.basicConfig(filename=sm.log[0], level=logging.INFO, force=True)
main(list(sm.input.metrics), sm.output.timeline, sm.output.amplitude, sm.output.stress)
