"""Report section "Where the published numbers come from: the printed equations": which reading of the
thesis' section 3.3 gives the published numbers (rule ``compute_printed_variant``), worded by
``templates/printed.md``."""
from __future__ import annotations

import math

import numpy as np
import pandas as pd

from ...analysis.tables import deviation_pct
from ...analysis.verdicts import deviation
from ..markdown import NOT_APPLICABLE, fmt, md_table
from .prose import fill

__all__ = ["printed_markdown"]

T = "printed"


def _rms_pct(df: pd.DataFrame, quantity: str) -> float:
    """RMS of the deviation from the published values (%) of one quantity."""
    d = df[df["quantity"] == quantity]
    return float(np.sqrt(np.mean(pd.Series(deviation_pct(d["value"], d["published"]), index=d.index) ** 2)))


def printed_markdown(forensic: pd.DataFrame | None) -> str:
    """Each hypothesis (reading of the printed equations) beside the published numbers.

    Parameters
    ----------
    forensic : pandas.DataFrame or None
        Columns hypothesis, quantity, case, value, published; the first hypothesis is the corrected system,
        the second the printed equations read literally.

    Returns
    -------
    str
    """
    if forensic is None or forensic.empty:
        return fill(T, "not_computed")
    hyps = list(dict.fromkeys(forensic["hypothesis"]))
    rows = []
    for (quantity, case), grp in forensic.groupby(["quantity", "case"], sort=False):
        vals = grp.set_index("hypothesis")["value"]
        pub_v = float(grp["published"].iloc[0])
        cells = []
        for h in hyps:
            v = float(vals.get(h, math.nan))
            cells.append(fill(T, "cell", value=v, deviation_pct=deviation(v, pub_v)) if math.isfinite(v)
                         else NOT_APPLICABLE)
        rows.append([case, quantity, fmt(pub_v)] + cells)
    literal = forensic[forensic["hypothesis"] == hyps[1]]
    corrected = forensic[forensic["hypothesis"] == hyps[0]]
    text = fill(T, "intro", rms_literal_pct=_rms_pct(literal, "T_s dominant (h)"),
                rms_corrected_pct=_rms_pct(corrected, "T_s dominant (h)"))
    return text + "\n\n" + md_table(["case", "quantity", "published"] + hyps, rows)
