"""Snakemake rule plot_design_figures: chapter-2 design curves of every preset (PNG and PDF)."""
import logging
from pathlib import Path

from sepipe import compose
from sepipe.pipeline.parameters import to_params
from sepipe.rendering import figures as plotting

sm = snakemake  # noqa: F821  (injected by Snakemake)
logging.basicConfig(filename=sm.log[0], level=logging.INFO, force=True)
params = {preset: to_params(compose([f"constants={preset}"])) for preset in sm.params.presets}
for fig, png in ((plotting.design_profiles(params), sm.output.area_tension_png),
                 (plotting.counterweight_vs_length(params), sm.output.counterweight_png)):
    logging.info("wrote %s", ", ".join(map(str, plotting.save(fig, Path(png).with_suffix("")))))
