"""The one markdown table writer and the number formatters of the rendered outputs.

Every markdown table of the pipeline (``data/tables/{preset}/*.md``, the convergence tables and the tables of
``report/REPRODUCTION.md``) is written by :func:`markdown`; :func:`md_table` is its form for preformatted cells.
Two number formatters: :func:`format_number` (significant digits, NaN as ``n/a``, used by :func:`markdown`
for numeric cells) and :func:`fmt` (a ``str.format`` spec, ``—`` for None/NaN, used for the report's cells and
prose).

Examples
--------
>>> fmt(1.23456, "{:.2f}"), fmt(float("nan")), fmt(None)
('1.23', '—', '—')
>>> print(md_table(["a", "b"], [["1", "x"]]))
| a   | b   |
| --- | --- |
| 1   | x   |
"""
from __future__ import annotations

import math
from collections.abc import Iterable, Sequence

import numpy as np
import pandas as pd

__all__ = ["NOT_APPLICABLE", "fmt", "format_number", "markdown", "md_table"]

NOT_APPLICABLE = "—"  # what fmt() writes for a missing or non-finite number


def format_number(value, digits: int = 4) -> str:
    """One table cell: ``value`` with ``digits`` significant digits.

    Parameters
    ----------
    value : object
        A bool, integer, float or anything else (written with ``str``, ``|`` escaped).
    digits : int
        Significant digits of a float.

    Returns
    -------
    str
        ``n/a`` for NaN; a whole float below 1e6 as an integer (a count or a round published value); a float
        in [1e-3, 1e6) in fixed notation, otherwise in scientific notation.
    """
    if isinstance(value, (bool, np.bool_)):
        return str(bool(value))
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        v = float(value)
        if math.isnan(v):
            return "n/a"
        if v.is_integer() and abs(v) < 1e6:
            return str(int(v))  # a count or a round published value: 50, 330, N = 14
        if 1e-3 <= abs(v) < 1e6:
            decimals = max(digits - 1 - int(math.floor(math.log10(abs(v)))), 0)
            return f"{v:.{decimals}f}"
        return f"{v:.{digits - 1}e}"
    return str(value).replace("|", "\\|")


_format = format_number  # the name it had in sepipe.analysis.tables


def markdown(df: pd.DataFrame, caption: str = "", notes: Sequence[str] = (),
             digits: int = 4, pad: bool = True) -> str:
    """GitHub pipe table of a DataFrame.

    Parameters
    ----------
    df : pandas.DataFrame
        The table; numeric columns are right-aligned, cells are written by :func:`format_number`.
    caption : str
        Bold caption line above the table (none if empty).
    notes : sequence of str
        Note lines below the table, as a bullet list.
    digits : int
        Significant digits of float cells.
    pad : bool
        Pad each column to one width (off for tables of long text cells, which would otherwise pad every row
        to the longest).

    Returns
    -------
    str
        The markdown, ending in a newline.
    """
    cols = [str(c).replace("|", "\\|") for c in df.columns]
    numeric = [pd.api.types.is_numeric_dtype(df[c]) for c in df.columns]
    cells = [[format_number(v, digits) for v in row] for row in df.itertuples(index=False)]
    width = [max([len(c)] + [len(r[i]) for r in cells] + [3]) if pad else 3 for i, c in enumerate(cols)]

    def line(items):
        return "| " + " | ".join(s.rjust(w) if num else s.ljust(w)
                                 for s, w, num in zip(items, width, numeric)) + " |"

    rule = "| " + " | ".join(("-" * (w - 1) + ":") if num else "-" * w for w, num in zip(width, numeric)) + " |"
    out = [f"**{caption}**", ""] if caption else []
    out += [line(cols), rule] + [line(r) for r in cells]
    if notes:
        out += [""] + [f"- {n}" for n in notes]
    return "\n".join(out) + "\n"


def md_table(headers: Sequence[str], rows: Iterable[Sequence]) -> str:
    """A GitHub markdown table of preformatted cells (unpadded), without a trailing newline.

    Parameters
    ----------
    headers : sequence of str
        Column names.
    rows : iterable of sequences
        The cells of each row, usually strings formatted with :func:`fmt`.

    Returns
    -------
    str
        The table written by :func:`markdown` with ``pad=False``.
    """
    return markdown(pd.DataFrame(list(rows), columns=list(headers)), pad=False).rstrip("\n")


def fmt(x, spec: str = "{:.3f}") -> str:
    """A number for the report's text and cells.

    Parameters
    ----------
    x : object
        A number (or anything ``float`` accepts).
    spec : str
        A ``str.format`` spec with one field, e.g. ``"{:+.2f}"``.

    Returns
    -------
    str
        :data:`NOT_APPLICABLE` (``—``) for None, NaN or infinity; ``str(x)`` if ``x`` is not a number.
    """
    try:
        return NOT_APPLICABLE if x is None or not np.isfinite(float(x)) else spec.format(float(x))
    except (TypeError, ValueError):
        return str(x)
