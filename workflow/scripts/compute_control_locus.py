"""Snakemake rule compute_control_locus: the closed-loop modes of the paid-out anchor against the gain, and the
optimal gain, on the first control case's model (sepipe.analysis.control_locus)."""
import logging

import pandas as pd

from sepipe.analysis.control_locus import locus_table
from sepipe.pipeline.files import atomic_output

sm = snakemake  # noqa: F821  (injected by Snakemake)
logging.basicConfig(filename=sm.log[0], level=logging.INFO, force=True)
table, best = locus_table(list(sm.params.overrides))
with atomic_output(sm.output.locus) as tmp_locus, atomic_output(sm.output.best) as tmp_best:
    table.to_csv(tmp_locus, index=False)
    pd.DataFrame({"best_gain": [best]}).to_csv(tmp_best, index=False)
logging.info("optimal gain %.6f; %d locus rows", best, len(table))
