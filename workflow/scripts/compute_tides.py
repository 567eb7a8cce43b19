"""Snakemake rule compute_tides: the tides study (issue 22; sepipe.analysis.tide_study): the linear planar
ribbon's periods and steady response at every tidal line against the taper ratio, at two resolutions
(``pearson``), and the out-of-plane pendulum's detuning against the counterweight and the ribbon's length
(``detuning``), the ribbon of the study's first case under its preset."""
import logging

from sepipe.analysis import tide_study
from sepipe.pipeline.files import atomic_output

sm = snakemake  # noqa: F821  (injected by Snakemake)
logging.basicConfig(filename=sm.log[0], level=logging.INFO, force=True,
                    format="%(asctime)s %(levelname)s %(name)s: %(message)s")
overrides = list(sm.params.overrides)
settings = dict(sm.params.settings)
tables = {"pearson": tide_study.pearson_table(overrides, tuple(settings["tapers"]), tuple(settings["resolutions"])),
          "detuning": tide_study.detuning_table(overrides, {k: list(v) for k, v in settings["detuning"].items()},
                                                n_modes=int(min(settings["resolutions"])))}
for name, table in tables.items():
    with atomic_output(getattr(sm.output, name)) as tmp:
        table.to_csv(tmp, index=False)
logging.info("rows %s", {k: len(v) for k, v in tables.items()})
