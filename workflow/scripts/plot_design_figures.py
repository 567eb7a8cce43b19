"""Snakemake rule plot_design_figures: chapter-2 design curves of every preset (PNG and PDF)."""
import logging
from pathlib import Path

from sepipe import compose
from sepipe.pipeline.parameters import to_params
from sepipe.rendering.design_figures import counterweight_vs_length, design_profiles
from sepipe.rendering.style import save

sm = snakemake  # noqa: F821  (injected by Snakemake)
logging.basicConfig(filename=sm.log[0], level=logging.INFO, force=True)
params = {preset: to_params(compose([f"constants={preset}"])) for preset in sm.params.presets}
for fig, png in ((design_profiles(params), sm.output.area_tension_png),
                 (counterweight_vs_length(params), sm.output.counterweight_png)):
    logging.info("wrote %s", ", ".join(map(str, save(fig, Path(png).with_suffix("")))))
