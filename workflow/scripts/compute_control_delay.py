"""Snakemake rule compute_control_delay: the delayed tension loop converged in the resolution (issue 27): the
largest growth rate against the sensor delay on refined FEM meshes beside the continuum prediction, the same
number against N and n_elements at 10 s, the first mode against the delay (lagging and ideal servo, 4 lags and
1), and the margins against a wrong static compensation or tension gain (sepipe.analysis.delay_study,
sepipe.analysis.control_margins), each actuator at its ideal-sensor optimal gain."""
import logging
import os
from concurrent.futures import ProcessPoolExecutor

# one BLAS thread per process: the pool's two workers fill the rule's two threads; Snakemake sets the BLAS threads
# to the rule's (2), and two workers with two BLAS threads each ran the study more than 3 times slower
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = "1"

from sepipe.analysis import control_margins, delay_study
from sepipe.pipeline.files import atomic_output

sm = snakemake  # noqa: F821  (injected by Snakemake)
logging.basicConfig(filename=sm.log[0], level=logging.INFO, force=True,
                    format="%(asctime)s %(levelname)s %(name)s: %(message)s")
overrides = list(sm.params.overrides)
settings = dict(sm.params.settings)
gains = delay_study.optimal_gains(overrides)
resolutions = {("assumed_modes", "legendre_log"): (12, 24, 48),
               ("assumed_modes", "sine"): tuple(settings["n_modes"]), ("fem", ""): tuple(settings["fem_elements"])}
# the (actuator, delay) units of the converged table on the rule's threads (each unit is independent)
with ProcessPoolExecutor(max_workers=max(1, int(sm.threads))) as pool:
    converged = delay_study.delay_table(overrides, delays=tuple(settings["delays_s"]), gains=gains,
                                        mesh_max=int(settings["mesh_max"]), map=pool.map)
tables = {"converged": converged,
          "resolution": delay_study.resolution_table(overrides, gains=gains, resolutions=resolutions),
          "first": delay_study.first_mode_table(overrides, gains=gains),
          "margins": control_margins.margin_table(overrides, gains)}
for name, table in tables.items():
    with atomic_output(getattr(sm.output, name)) as tmp:
        table.to_csv(tmp, index=False)
logging.info("gains %s; rows %s", gains, {k: len(v) for k, v in tables.items()})
