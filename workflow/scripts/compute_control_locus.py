"""Snakemake rule compute_control_locus: the closed-loop modes of each actuator (anchor, counterweight) against
the gain, the optimal gains, and the first mode and fastest-growing mode against the sensor delay, on the first
control case's model (sepipe.analysis.control_locus)."""
import logging

from sepipe.analysis.control_locus import delay_table, locus_table
from sepipe.pipeline.files import atomic_output

sm = snakemake  # noqa: F821  (injected by Snakemake)
logging.basicConfig(filename=sm.log[0], level=logging.INFO, force=True)
overrides = list(sm.params.overrides)
table, best = locus_table(overrides)
delays = delay_table(overrides)
with (atomic_output(sm.output.locus) as tmp_locus, atomic_output(sm.output.best) as tmp_best,
      atomic_output(sm.output.delay) as tmp_delay):
    table.to_csv(tmp_locus, index=False)
    best.to_csv(tmp_best, index=False)
    delays.to_csv(tmp_delay, index=False)
logging.info("optimal gains %s; %d locus rows; %d delay rows", best.to_dict("records"), len(table), len(delays))
