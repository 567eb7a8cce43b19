"""Snakemake rule compute_planar_modes: the planar study's mode tables (sepipe.analysis.planar_study) on the first
planar case's ribbon: the convergence of the planar periods in N and in FEM elements, and the in-plane and
out-of-plane periods against the station mass and the counterweight scale."""
import logging

from sepipe.analysis.planar_study import convergence_table, period_table
from sepipe.pipeline.files import atomic_output

sm = snakemake  # noqa: F821  (injected by Snakemake)
logging.basicConfig(filename=sm.log[0], level=logging.INFO, force=True)
overrides = list(sm.params.overrides)
conv = convergence_table(overrides)
periods = period_table(overrides)
with atomic_output(sm.output.convergence) as tmp_conv, atomic_output(sm.output.periods) as tmp_per:
    conv.to_csv(tmp_conv, index=False)
    periods.to_csv(tmp_per, index=False)
logging.info("%d convergence rows, %d period rows", len(conv), len(periods))
