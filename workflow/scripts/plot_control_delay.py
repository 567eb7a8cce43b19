"""Snakemake rule plot_control_delay: the delay study's figures for report/STUDIES.md (PNG): ``delay_growth``, the
largest growth rate against the sensor delay (rule compute_control_delay's ``converged`` table), and
``delay_tradeoff``, the first mode's decay against the delay for 4 lags and 1 (its ``first`` table)."""
import logging

from sepipe.analysis.catalog import read_table
from sepipe.rendering.control_delay_figures import plot_delay, plot_tradeoff

sm = snakemake  # noqa: F821  (injected by Snakemake)
logging.basicConfig(filename=sm.log[0], level=logging.INFO, force=True)
plot_delay(read_table(sm.input.converged, "converged delay table"), sm.output.delay_growth)
plot_tradeoff(read_table(sm.input.first, "first-mode table"), sm.output.delay_tradeoff)
logging.info("figures %s, %s", sm.output.delay_growth, sm.output.delay_tradeoff)
