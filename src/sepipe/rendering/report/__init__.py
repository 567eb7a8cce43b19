"""The reproduction report ``report/REPRODUCTION.md``: thesis tables beside ours, verdicts and explanations.

:func:`build_report` assembles the sections; each section module formats the frames and records of
:mod:`sepipe.analysis.verdicts` (and :mod:`sepipe.analysis.sensitivity`'s tables) and takes its wording from
``src/sepipe/rendering/templates/<section>.md`` (:mod:`.prose`). Every result in the text is formatted from
these frames and every published result from :mod:`sepipe.analysis.published`; the only numbers typed into the
templates are the thesis' inputs that name a preset or a case (R_G = 42164 km, m_c = 330 t, d_e = 20000 km, ...).

The report names no version or commit (an unchanged result leaves the committed file unchanged); rule
``make_report`` writes each build's provenance to ``data/report/provenance.yaml``. The CI check of its numbers
on a reduced grid is :mod:`sepipe.analysis.regression`.
"""
from __future__ import annotations

from ...analysis import verdicts
from .balance import balance_markdown
from .cause import cause_markdown, sensitivity_markdown
from .conclusions import conclusions_markdown
from .convergence import convergence_markdown
from .figure_table import figures_markdown
from .printed import printed_markdown
from .prose import fill
from .tables import design_markdown, tables_markdown

__all__ = ["PROVENANCE", "balance_markdown", "build_report", "cause_markdown", "conclusions_markdown",
           "convergence_markdown", "design_markdown", "figures_markdown", "printed_markdown",
           "sensitivity_markdown", "tables_markdown"]

PROVENANCE = "data/report/provenance.yaml"  # where rule make_report records each build (not committed)


def build_report(cat, sens, attr, design, linear, figure_paths=(), own_figures=(), meta=None,
                 forensic=None, balance=None, explanations=None) -> str:
    """The whole ``REPRODUCTION.md`` as a string.

    Parameters
    ----------
    cat : pandas.DataFrame
        Run catalog of the report's cases (both presets).
    sens, attr, design, linear : pandas.DataFrame
        :mod:`sepipe.analysis.sensitivity`'s sensitivity, attribution, design-check and linear-period tables.
    figure_paths : iterable of str
        The pipeline's thesis figures that exist, linked from the figure table.
    own_figures : iterable of (str, path)
        The report's own figures, embedded below the figure table.
    meta : mapping, optional
        ``provenance``: the file named in the head as the record of each build (default :data:`PROVENANCE`).
        Other keys (``version``, ``commit``) are not written: they go to that file, not into the report.
    forensic : pandas.DataFrame, optional
        The printed-equations variant (rule ``compute_printed_variant``).
    balance : pandas.DataFrame, optional
        The climber balance (rule ``compute_climber_balance``).
    explanations : pandas.DataFrame, optional
        Scores of the competing stiff-upper-ribbon explanations (rule ``compute_printed_variant``,
        :func:`sepipe.forensics.explanations.explanation_scores`); None: that subsection reads "not computed".

    Returns
    -------
    str
    """
    tab = verdicts.thesis_tables(cat)
    conv = verdicts.convergence_table(cat, linear)
    verdict = verdicts.convergence_verdict(conv)
    sections = [
        ("verdicts", conclusions_markdown(verdicts.conclusions(cat, sens, design, verdict))),
        ("tables", tables_markdown(tab)),
        ("figures", figures_markdown(cat, design, figure_paths, own_figures)),
        ("printed", printed_markdown(forensic, explanations)),
        ("cause", cause_markdown(sens, attr, design)),
        ("sensitivity", sensitivity_markdown(sens, attr, design)),
        ("convergence", convergence_markdown(conv, verdict, linear)),
        ("design", design_markdown(design)),
        ("balance", balance_markdown(balance)),
    ]
    parts = [fill("report", "head", provenance=(meta or {}).get("provenance", PROVENANCE))]
    parts += [fill("report", f"section.{name}") + "\n\n" + body for name, body in sections]
    parts.append(fill("report", "regenerating"))
    return "\n\n".join(parts) + "\n"
