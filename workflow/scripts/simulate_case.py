"""Snakemake rule simulate_case: every sweep member of one case under one preset, and their list runs.csv."""
import logging
import math
from pathlib import Path

from sepipe.pipeline.compose import compose
from sepipe.pipeline.runner import run_case, sweep_members

sm = snakemake  # noqa: F821  (injected by Snakemake)
logging.basicConfig(filename=sm.log[0], level=logging.INFO, force=True)
outdir = Path(sm.output[0]).parent
overrides = [f"constants={sm.wildcards.preset}", f"case={sm.wildcards.case}", *sm.params.overrides]
only = None
if sm.params.get("values") is not None:  # a reduced sweep (tiny config): the members with these values
    base = compose(overrides)
    if base.sweep.get("members"):  # named members: the values are their labels
        only = [str(v) for v in sm.params["values"]]
    else:
        wanted = [float(v) for v in sm.params["values"]]
        only = [label for (label, _), v in zip(sweep_members(base), base.sweep["values"])
                if any(math.isclose(float(v), w, rel_tol=1e-9) for w in wanted)]
# progress lines go to the job's log, only with SEPIPE_PROGRESS=on (the log is not a terminal)
with open(sm.log[0], "a", buffering=1) as log:
    paths = run_case(overrides, outdir, only=only, report_to=log)  # metrics: rule extract_metrics
logging.info("wrote %d runs to %s", len(paths), outdir)
