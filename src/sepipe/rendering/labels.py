"""Names the rendered outputs give to the analysis' keys (convergence sources, FEM references, quantities)."""
from __future__ import annotations

__all__ = ["CONVERGENCE_QUANTITIES", "SOURCE_NAMES", "fem_name"]

# sepipe.analysis.convergence's ``source`` column -> its name in tables and legends
SOURCE_NAMES = {"assumed_modes_simulated": "assumed modes", "fem_simulated": "FEM simulated",
                "fem_linear_modes": "FEM linear modes"}
# the convergence study's quantities -> their short names in the report
CONVERGENCE_QUANTITIES = {"first_mode_period_h": "T_1 linear", "station_period_h": "T dominant",
                          "station_amplitude_km": "A_s"}


def fem_name(source: str | None, resolution) -> str:
    """The FEM reference of a convergence row, e.g. ``"1000-element FEM (linear modes)"``.

    Parameters
    ----------
    source : str or None
        ``"fem_linear_modes"`` or ``"fem_simulated"``; None: there is no FEM reference.
    resolution : int or float
        Elements per ribbon segment.

    Returns
    -------
    str
        ``"no FEM"`` when ``source`` is None.
    """
    if source is None:
        return "no FEM"
    kind = "linear modes" if source == "fem_linear_modes" else "simulated"
    return f"{int(resolution)}-element FEM ({kind})"
