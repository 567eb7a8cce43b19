"""Report section "Beyond the thesis: balancing a climber anywhere on the ribbon"
(:mod:`sepipe.analysis.climber_balance`), worded by ``templates/balance.md``."""
from __future__ import annotations

import pandas as pd

from ...analysis.tables import deviation_pct
from ..markdown import fmt, md_table
from .prose import fill

__all__ = ["balance_markdown"]

T = "balance"
SHOWN_POSITIONS_KM = (2000.0, 6000.0, 10000.0, 20000.0, 30000.0, 40000.0, 60000.0, 90000.0)


def balance_markdown(bal: pd.DataFrame | None) -> str:
    """The elastic counterweight increment against the rigid formulas, a table of positions and the figure.

    Parameters
    ----------
    bal : pandas.DataFrame or None
        :func:`sepipe.analysis.climber_balance.balance_table`.

    Returns
    -------
    str
    """
    if bal is None or bal.empty:
        return fill(T, "not_computed")
    lower = bal[bal["on"] == "lower ribbon"]
    # eq. 4.5 solved against the elastic answer (%)
    rel = pd.Series(deviation_pct(bal["ratio_eq_4_5"], bal["ratio_elastic"]), index=bal.index)
    peak = lower.loc[lower["ratio_elastic"].idxmax()]
    picks = bal[bal["position_km"].isin(SHOWN_POSITIONS_KM)]
    rows = [[fmt(r["position_km"], "{:.0f}"), fmt(r["altitude_km"], "{:.0f}"), r["on"],
             fmt(r["station_shift_per_tonne_km"], "{:+.3f}"), fmt(r["ratio_elastic"]), fmt(r["ratio_eq_4_5"]),
             fmt(r["ratio_eq_4_6_printed"])] for _, r in picks.iterrows()]
    below = (lower["ratio_eq_4_6_printed"] < lower["ratio_elastic"]).all()
    text = fill(T, "intro", upper_max_pct=rel[bal["on"] == "upper ribbon"].abs().max(),
                lower_max_pct=rel[bal["on"] == "lower ribbon"].max(), peak_ratio=peak["ratio_elastic"],
                peak_altitude_km=peak["altitude_km"],
                printed_relation=fill(T, "printed_relation.below" if below else "printed_relation.not_below"))
    return (text + "\n\n"
            + md_table(["d_e (km, unstretched)", "altitude (km)", "on", "station shift (km per t of climber)",
                        "Delta m_c / m_e elastic", "eq. 4.5 solved", "eq. 4.6 printed"], rows)
            + "\n\n![climber balance](figures/climber_balance.png)")
