"""Snakemake rule plot_planar: the planar study's figures for report/STUDIES.md (PNG).

Inputs: ``metrics`` (the planar cases' run tables; run files opened from their ``path`` column) and ``periods``
(rule compute_planar_modes). Outputs: ``libration`` (the planar_transit_time runs against time), ``residual``
(residual pendulum libration against transit time, mass and the second climber's delay) and ``periods``.
"""
import logging

import xarray as xr

from sepipe.analysis.catalog import read_table, read_tables
from sepipe.rendering.planar_figures import plot_libration, plot_periods, plot_residual

sm = snakemake  # noqa: F821  (injected by Snakemake)
logging.basicConfig(filename=sm.log[0], level=logging.INFO, force=True)
cat = read_tables(list(sm.input.metrics))
runs = cat[cat["case"] == "planar_transit_time"].sort_values("climber_speed_km_h")
plot_libration([xr.load_dataset(p, engine="netcdf4") for p in runs["path"]],
               [f"{v:g} km/h" for v in runs["climber_speed_km_h"]], sm.output.libration)
plot_residual(cat, sm.output.residual)
plot_periods(read_table(sm.input.periods, "periods"), sm.output.periods)
logging.info("%d planar runs -> %s", len(cat), list(sm.output))
