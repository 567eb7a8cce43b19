"""Snakemake rule make_studies_report: report/STUDIES.md, sepipe's studies beyond the thesis.

Inputs: ``metrics`` (the per-case run tables of the transit cases) and the figures of rule plot_transit
(``timeline``, ``amplitude``, ``stress``); ``control_metrics`` (the control cases' run tables; the run files are
opened from their ``path`` column for the settings the tables do not carry,
:func:`sepipe.rendering.control_figures.with_run_settings`), ``locus``, ``best`` and ``delay`` (rule
compute_control_locus: the closed-loop branches of each actuator, one row per actuator with its optimal gain,
and the sensor-delay table) and the figures of rule plot_control (``damping``, ``controlled``); ``delay_converged``,
``delay_resolution``, ``delay_first``, ``delay_margins`` (rule compute_control_delay) and the figures
``delay_growth``, ``delay_tradeoff`` (rule plot_control_delay); ``planar_metrics``, ``planar_modes``,
``planar_period_table`` and the ``planar_*`` figures (rules compute_planar_modes, plot_planar);
``tides_metrics``, ``tides_pearson``, ``tides_detuning`` and the ``tides_fig_*`` figures (rules compute_tides,
plot_tides, the tides cases' metrics). Figures are
linked relative to the report's folder; the control section follows the transit section
(``studies_report(..., extra_sections=...)``). The report is written atomically: an interrupted rule leaves the
previous one, never half a file.
"""
import logging
import os
from pathlib import Path

from sepipe.analysis.catalog import read_table, read_tables
from sepipe.pipeline.files import atomic_output
from sepipe.rendering.control_figures import with_run_settings
from sepipe.rendering.report.control import control_markdown
from sepipe.rendering.report.planar import planar_markdown
from sepipe.rendering.report.tides import tides_markdown
from sepipe.rendering.report.transit import studies_report


def control_section(control_metrics, locus, best, delay, figures: dict, converged: dict | None = None) -> str:
    """The control section from the rule's inputs (paths); ``figures``: name -> path relative to the report;
    ``converged``: name -> path of the converged delay tables (rule compute_control_delay)."""
    control = with_run_settings(read_tables(control_metrics))
    tables = {name: read_table(path, f"delay table {name}") for name, path in (converged or {}).items()}
    return control_markdown(control, read_table(locus, "locus"), read_table(best, "optimal gains"), figures,
                            delay=read_table(delay, "sensor-delay table"), converged=tables or None)


def relative(inputs, names, out: Path) -> dict:
    return {name: Path(os.path.relpath(getattr(inputs, name), out.parent)).as_posix() for name in names}


def main(sm) -> None:
    logging.basicConfig(filename=sm.log[0], level=logging.INFO, force=True)
    out = Path(sm.output.report)
    cat = read_tables(sm.input.metrics)
    figures = relative(sm.input, ("timeline", "amplitude", "stress"), out)
    control_figures = relative(sm.input, ("damping", "controlled", "delay_growth", "delay_tradeoff"), out)
    converged = {name: getattr(sm.input, f"delay_{name}") for name in ("converged", "resolution", "first", "margins")}
    section = control_section(sm.input.control_metrics, sm.input.locus, sm.input.best, sm.input.delay,
                              control_figures, converged)
    planar_figures = {name: Path(os.path.relpath(getattr(sm.input, f"planar_{name}"), out.parent)).as_posix()
                      for name in ("libration", "residual", "periods")}
    planar = planar_markdown(read_tables(sm.input.planar_metrics), read_table(sm.input.planar_modes, "modes"),
                             read_table(sm.input.planar_period_table, "periods"), planar_figures)
    tides = tides_markdown(read_table(sm.input.tides_pearson, "tides taper table"),
                           read_table(sm.input.tides_detuning, "tides detuning table"),
                           read_tables(sm.input.tides_metrics),
                           {k[len("tides_fig_"):]: v for k, v in
                            relative(sm.input, ("tides_fig_periods", "tides_fig_response"), out).items()})
    text = studies_report(cat, figures, extra_sections=[section, planar, tides])
    with atomic_output(out) as tmp:
        tmp.write_text(text, encoding="utf-8")
    logging.info("%d transit runs of cases %s, control inputs %s, figures %s -> %s", len(cat),
                 sorted(cat["case"].unique()), [sm.input.locus, sm.input.best, sm.input.delay],
                 {**figures, **control_figures}, out)


if "snakemake" in globals():  # run by Snakemake (importable without it, for a by-hand run)
    main(snakemake)  # noqa: F821  (injected by Snakemake)
