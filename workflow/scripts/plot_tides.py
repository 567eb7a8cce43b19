"""Snakemake rule plot_tides: the tides study's figures (sepipe.rendering.tide_figures): the periods against
the taper ratio with the tidal lines, and the steady response at the strongest lines."""
from sepipe.analysis.catalog import read_table
from sepipe.rendering.tide_figures import plot_periods, plot_response

sm = snakemake  # noqa: F821  (injected by Snakemake)
table = read_table(sm.input.pearson, "tides taper table")
plot_periods(table, sm.output.periods)
plot_response(table, sm.output.response)
