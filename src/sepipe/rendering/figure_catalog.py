"""The one catalogue of the thesis' Figures 4.1-4.14: what each shows, its caption and its published numbers.

Used by the figure code (:mod:`sepipe.rendering.figures` draws each entry, titled with :attr:`ThesisFigure.title`)
and by the report (:mod:`sepipe.rendering.report.figure_table` sets :attr:`ThesisFigure.numbers` beside ours).
Every published number comes from :mod:`sepipe.analysis.published`; the numbers typed here are the thesis'
inputs that name a sweep member (m_s = 50 t, m_c = 300 t, ...).
"""
from __future__ import annotations

from dataclasses import dataclass

from ..analysis import published as pub

__all__ = ["CATALOG", "SWEEP_COLUMNS", "ThesisFigure", "by_id"]

# case -> the run-catalog column holding its sweep value (sepipe.analysis.catalog)
SWEEP_COLUMNS = {"station_mass": "station_mass_t", "counterweight_mass": "counterweight_scale",
                 "climber_mass": "climber_mass_kg"}


@dataclass(frozen=True)
class ThesisFigure:
    """One thesis figure.

    Attributes
    ----------
    number : int
        k of Fig. 4.k.
    drawing : str
        Name of the drawing function in :mod:`sepipe.rendering.figures`.
    case : str or None
        The case whose run is drawn; None: drawn from the preset's parameters alone (Fig. 4.13).
    value : float or None
        Sweep value of the member drawn; None for a case without a sweep.
    title : str
        The thesis caption with its published numbers, the title of our figure.
    caption : str
        The short caption of the report's figure table.
    numbers : str
        The published numbers of the caption or of its paragraph, as the report quotes them.
    report_row : tuple of (str, float) or None
        ``(case, sweep value)`` of the run-catalog row the report quotes, when it is not the drawn run: the
        baseline of Fig. 4.5 is the station-mass member m_s = 200 t, which the report's catalog holds.
    """

    number: int
    drawing: str
    case: str | None
    value: float | None
    title: str
    caption: str
    numbers: str
    report_row: tuple[str, float] | None = None

    @property
    def id(self) -> str:
        """``"4_01"`` .. ``"4_14"``: the file name stem ``fig_<id>`` and the key of ``figures.FIGURES``."""
        return f"4_{self.number:02d}"

    def row_selector(self) -> tuple[str | None, dict]:
        """``(case, {column: value})`` of the run-catalog row the report quotes (case None: no run)."""
        case, value = self.report_row or (self.case, self.value)
        return case, ({SWEEP_COLUMNS[case]: value} if case in SWEEP_COLUMNS and value is not None else {})


_PERIOD_H = pub.TABLE_4_1_PERIOD_H  # T_s (h) by m_s (t)
_AMPLITUDE_KM = pub.TABLE_4_2_AMPLITUDE_KM  # A_s (km) by m_s (t)
_CLIMBER_AMPLITUDE_KM = pub.TABLE_4_3_AMPLITUDE_KM  # A_s (km) by m_e (kg)
_CW_ROWS = pub.COUNTERWEIGHT_ROWS  # m_c (t) -> (T_s h, A_s km, A_c km)
_MC = pub.NOMINAL_COUNTERWEIGHT_T
_U1H = "Relative oscillation of the station w.r.t. GEO (u_1H), m_s = 200 t"
_OFFSET = (f"+{pub.OFFSET_MAX_ABOVE_KM:g} / -{pub.OFFSET_MAX_BELOW_KM:g} km, "
           f"A_s = {pub.OFFSET_AMPLITUDE_KM:g} km")


def _counterweight(number: int, m_c: float, change: str, extremum: str, caption_note: str = "",
                   title_note: str = "") -> ThesisFigure:
    """Figs. 4.6-4.9: u_1H for a counterweight m_c (t), i.e. the sweep value m_c / 330 t."""
    return ThesisFigure(
        number, "station_u1h", "counterweight_mass", m_c / _MC,
        f"Fig. 4.{number}: {_U1H}, m_c = {m_c:g} t, {change} (thesis: A_s = {_CW_ROWS[m_c][1]:g} km{title_note})",
        f"u_1H, m_c = {m_c:g} t ({caption_note})", f"A_s ≈ {_CW_ROWS[m_c][1]:g} km, {extremum} at GEO")


def _climber(number: int, m_e: float) -> ThesisFigure:
    """Figs. 4.10-4.12: u_1H with a climber m_e (kg) at d_e = 20000 km."""
    a_s = _CLIMBER_AMPLITUDE_KM[m_e]
    return ThesisFigure(
        number, "station_u1h", "climber_mass", m_e,
        f"Fig. 4.{number}: station relative to GEO, m_e = {m_e:g} kg at d_e = 20000 km (thesis: A_s = {a_s} km)",
        f"u_1H, m_e = {m_e:g} kg", f"A_s = {a_s:g} km")


CATALOG: tuple[ThesisFigure, ...] = (
    ThesisFigure(1, "lower_ribbon", "station_mass", 50.0,
                 f"Fig. 4.1: Longitudinal oscillation of the lower ribbon, m_s = 50 t "
                 f"(thesis: A_s = {_AMPLITUDE_KM[50.0]} km)",
                 "Lower ribbon, m_s = 50 t", f"A ≈ {_AMPLITUDE_KM[50.0]:g} km"),
    ThesisFigure(2, "upper_ribbon", "station_mass", 50.0,
                 f"Fig. 4.2: Longitudinal oscillation of the upper ribbon, m_s = 50 t "
                 f"(thesis: amplitude about {pub.UPPER_AMPLITUDE_50T_KM} km)",
                 "Upper ribbon, m_s = 50 t", f"A(u_2) ≈ {pub.UPPER_AMPLITUDE_50T_KM:g} km"),
    ThesisFigure(3, "station_u1", "station_mass", 50.0,
                 f"Fig. 4.3: station u_1, m_s = 50 t (thesis: T_s = {_PERIOD_H[50.0]} h, "
                 f"A_s = {_AMPLITUDE_KM[50.0]} km)",
                 "Station u_1, m_s = 50 t", f"T_s = {_PERIOD_H[50.0]:.2f} h, A_s = {_AMPLITUDE_KM[50.0]:g} km"),
    ThesisFigure(4, "station_u1", "station_mass", 500.0,
                 f"Fig. 4.4: station u_1, m_s = 500 t (thesis: T_s = {_PERIOD_H[500.0]} h, "
                 f"A_s = {_AMPLITUDE_KM[500.0]} km)",
                 "Station u_1, m_s = 500 t",
                 f"T_s = {_PERIOD_H[500.0]:.2f} h, A_s = {_AMPLITUDE_KM[500.0]:g} km"),
    ThesisFigure(5, "station_u1h", "baseline", None,
                 f"Fig. 4.5: {_U1H}, m_c = 330 t (thesis: T_s = {_PERIOD_H[200.0]} h, "
                 f"A_s = {_AMPLITUDE_KM[200.0]} km)",
                 f"u_1H, m_s = 200 t, m_c = {_MC:g} t", f"A_s = {_AMPLITUDE_KM[200.0]:g} km, max at GEO",
                 report_row=("station_mass", 200.0)),
    _counterweight(6, 300.0, "10% decrease", "max", "-10 %"),
    _counterweight(7, 360.0, "10% increase", "min", "+10 %"),
    _counterweight(8, 313.5, "5% decrease", "max", "-5 %"),
    _counterweight(9, 346.5, "5% increase", "min", "+5 %; caption misprinted 313.5 t",
                   "; its caption repeats 313.5 t, a typo"),
    *(_climber(10 + k, m_e) for k, m_e in enumerate(sorted(_CLIMBER_AMPLITUDE_KM))),
    ThesisFigure(13, "counterweight_ratio", None, None, "Fig. 4.13: r_e^Δc = Δm_c / m_e versus d_e, eq. (4.6)",
                 "eq. 4.6: Delta m_c / m_e vs d_e", "analytic curve"),
    ThesisFigure(14, "station_offset", "station_offset", None,
                 f"Fig. 4.14: station relative to GEO, start {pub.OFFSET_START_KM:g} km above (thesis: "
                 f"max above {pub.OFFSET_MAX_ABOVE_KM:g} km, below {pub.OFFSET_MAX_BELOW_KM:g} km, "
                 f"A_s = {pub.OFFSET_AMPLITUDE_KM:g} km)",
                 f"Station started {pub.OFFSET_START_KM:g} km above GEO", _OFFSET),
)


def by_id(fig_id: str) -> ThesisFigure:
    """The catalogue entry of ``"4_01"`` .. ``"4_14"`` (KeyError for another id)."""
    for entry in CATALOG:
        if entry.id == fig_id:
            return entry
    raise KeyError(fig_id)
