"""Rendering: the figures, the markdown and the reproduction report (the top layer; imports analysis,
pipeline and physics, never the reverse).

- :mod:`.style`: the matplotlib set-up (Agg backend, figure creation, saving with fixed metadata);
- :mod:`.markdown`: the one markdown table writer and the number formatters;
- :mod:`.figure_catalog`: the one catalogue of the thesis' Figures 4.1-4.14;
- :mod:`.figures`, :mod:`.design_figures`, :mod:`.convergence_plot`: the pipeline's figures;
- :mod:`.labels`: names of the analysis' keys in tables and legends;
- :mod:`.report`: ``report/REPRODUCTION.md`` from per-section templates (``templates/*.md``) and its figures.
"""
