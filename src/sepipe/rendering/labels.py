"""Names the rendered outputs give to the analysis' keys (convergence sources, FEM references, quantities)."""
from __future__ import annotations

__all__ = ["CONVERGENCE_QUANTITIES", "SOURCE_NAMES", "fem_name"]

# sepipe.analysis.convergence's ``source`` column -> its name in tables and legends
SOURCE_NAMES = {"assumed_modes_simulated": "sine basis (simulated)",
                "legendre_simulated": "Legendre basis (simulated)",
                "sine_linear_modes": "sine basis (linear modes)",
                "legendre_linear_modes": "Legendre basis (linear modes)",
                "legendre_log_linear_modes": "Legendre in ln r (linear modes)", "fem_simulated": "FEM simulated",
                "fem_linear_modes": "FEM linear modes", "fem_extrapolated": "FEM extrapolated"}
# the convergence study's quantities -> their short names in the report
CONVERGENCE_QUANTITIES = {"first_mode_period_h": "T_1 linear", "second_mode_period_h": "T_2 linear",
                          "third_mode_period_h": "T_3 linear", "station_period_h": "T dominant",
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
    if source == "fem_extrapolated":
        return f"FEM linear modes extrapolated to h -> 0 (finest mesh {int(resolution)} elements)"
    kind = "linear modes" if source == "fem_linear_modes" else "simulated"
    return f"{int(resolution)}-element FEM ({kind})"
