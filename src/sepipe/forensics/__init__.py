"""Forensics of the thesis' printed equations: section 3.3 (eqs. 3.57-3.86) typed in as printed.

The printed nondimensional matrix equation is transcribed with one switch per typo, and hypotheses (sets of
switches, constants, solver settings) are measured against the published Tables 4.1-4.4:

- :mod:`.switches`: the typo and variant switches (:data:`TYPOS`, :data:`VARIANTS`, :data:`PRINTED`);
- :mod:`.transcription`: eq. (3.57) as printed, :func:`assemble` builds M, K, F(q), B;
- :mod:`.dynamics`: :func:`simulate_printed` (24 h from rest), :func:`linearize` and the linear periods;
- :mod:`.hypotheses`: :class:`Hypothesis`, :func:`measure`, :func:`scores`, :func:`subset_search`,
  :func:`forensic_table` (the reproduction report's table);
- :mod:`.explanations`: competing stiff-upper-ribbon explanations (upper basis from any k, the upper EA
  scaled, a rigid upper ribbon) on the same tables: :func:`explanation_table`, :func:`explanation_scores`;
- :mod:`.render`: :func:`report`, the markdown of docs/printed_equations.md;
- ``python -m sepipe.forensics [--no-search]`` prints that report.

Usage::

    p = sepipe.pipeline.parameters.to_params(sepipe.compose(["constants=thesis", "station.mass_t=50"]))
    run = simulate_printed(p, 5, {"k21_F2"})          # dict: t_h, station_km, ...
    linear_period_printed(p, 5, {"k21_F2"})            # first period (h)
"""
from .dynamics import (Linear, linear_period_printed, linear_periods_printed, linearize, simulate_printed,
                       station_equilibrium_km)
from .explanations import (Explanation, default_explanations, explanation_scores, explanation_table,
                           rigid_upper, stiffen_upper)
from .hypotheses import (CLIMBER_100, LIT, OMEGA_SIDEREAL, PRINTED_NO_XI1, Hypothesis, best_time_scale,
                         default_hypotheses, forensic_table, measure, offset_fit, scores, subset_search,
                         thesis_params)
from .render import report
from .switches import PRINTED, TYPOS, VARIANTS
from .transcription import Nondim, PrintedSystem, assemble, nondim, taper_lower, taper_upper

__all__ = [
    "TYPOS", "VARIANTS", "PRINTED",
    "Nondim", "nondim", "taper_lower", "taper_upper", "PrintedSystem", "assemble",
    "simulate_printed", "Linear", "linearize", "linear_periods_printed", "linear_period_printed",
    "station_equilibrium_km",
    "Hypothesis", "LIT", "PRINTED_NO_XI1", "CLIMBER_100", "OMEGA_SIDEREAL", "thesis_params", "default_hypotheses",
    "measure", "scores", "best_time_scale", "offset_fit", "subset_search", "forensic_table",
    "Explanation", "default_explanations", "explanation_table", "explanation_scores", "stiffen_upper",
    "rigid_upper",
    "report",
]
