"""The matplotlib set-up of every figure of the pipeline: backend, style, figure creation and saving.

Importing this module selects the non-interactive Agg backend (the pipeline runs without a display) before
``matplotlib.pyplot`` is imported; every rendering module takes ``plt`` from here. Figures are saved by
:func:`save` only, with fixed metadata so that a rebuild of an unchanged figure writes the same bytes.
"""
from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

__all__ = ["FIXED_PDF_METADATA", "FIXED_PNG_METADATA", "RC", "column", "figure", "plt", "save"]

# rcParams of every figure: none differ from matplotlib's defaults today (figures set fonts and line widths
# per call); a change here restyles every figure at once.
RC: dict = {}
matplotlib.rcParams.update(RC)

# savefig metadata without the run-dependent entries: no software version in PNGs, no dates in PDFs
FIXED_PNG_METADATA = {"Software": None}
FIXED_PDF_METADATA = {"CreationDate": None, "Creator": None, "Producer": None}


def figure(n_rows: int = 1, n_cols: int = 1, figsize=(8.0, 4.2), layout: str | None = "constrained",
           squeeze: bool = True):
    """A new figure and its axes.

    Parameters
    ----------
    n_rows, n_cols : int
        Grid of axes.
    figsize : tuple of float
        Width and height (inches).
    layout : {"constrained", None}
        Layout engine; None leaves the placement to the caller (e.g. ``fig.tight_layout()``).
    squeeze : bool
        As in :func:`matplotlib.pyplot.subplots`: a single Axes instead of a 1x1 array.

    Returns
    -------
    fig : matplotlib.figure.Figure
    axes : matplotlib.axes.Axes or numpy.ndarray of Axes
    """
    return plt.subplots(n_rows, n_cols, figsize=figsize, squeeze=squeeze, layout=layout)


def column(n_rows: int = 1, height: float = 4.2):
    """A column of ``n_rows`` axes, 8 inches wide, the layout of the thesis and design figures.

    Parameters
    ----------
    n_rows : int
        Number of axes, stacked.
    height : float
        Height of one row (inches) for a single row; ``n_rows`` rows take ``height * n_rows ** 0.8``.

    Returns
    -------
    fig : matplotlib.figure.Figure
    axes : numpy.ndarray of Axes
        One-dimensional, top to bottom.
    """
    fig, axes = figure(n_rows, 1, figsize=(8.0, height * n_rows ** 0.8), squeeze=False)
    return fig, axes[:, 0]


def save(fig, stem, formats: Iterable[str] = ("png", "pdf"), dpi: float = 150,
         software_tag: bool = False) -> list[Path]:
    """Write ``fig`` to ``stem.<format>`` for each format and close it.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure; closed afterwards.
    stem : str or pathlib.Path
        Output path without suffix (a suffix is replaced); its folder is created.
    formats : iterable of {"png", "pdf"}
        Formats to write.
    dpi : float
        Resolution of the PNG.
    software_tag : bool
        Keep matplotlib's own PNG metadata (the ``Software`` entry with its version) instead of
        :data:`FIXED_PNG_METADATA`. The report's own figures have carried it since they were first
        committed; it is kept there so that they stay byte-identical on the same matplotlib.

    Returns
    -------
    list of pathlib.Path
        The files written, in the order of ``formats``.
    """
    stem = Path(stem)
    stem.parent.mkdir(parents=True, exist_ok=True)
    paths = []
    for ext in formats:
        path = stem.with_suffix(f".{ext}")
        if ext == "png":
            fig.savefig(path, dpi=dpi, **({} if software_tag else {"metadata": FIXED_PNG_METADATA}))
        elif ext == "pdf":
            fig.savefig(path, metadata=FIXED_PDF_METADATA)
        else:
            raise ValueError(f"save: unknown format {ext!r}")
        paths.append(path)
    plt.close(fig)
    return paths


def placeholder(path, note: str) -> Path:
    """An empty PNG at ``path`` that says why it is empty (a rule's output must exist)."""
    fig, ax = figure(figsize=(8.0, 3.0))
    ax.set_axis_off()
    ax.text(0.5, 0.5, note, ha="center", va="center", transform=ax.transAxes, color="0.4")
    return save(fig, path, formats=("png",), dpi=120)[0]
