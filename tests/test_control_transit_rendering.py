"""The climber-transit part of the control section (sepipe.rendering.report.control_transit) on hand-made rows."""
import math

import pandas as pd

from sepipe.rendering.report.control_transit import transit_section


def _rows():
    base = dict(case="control_transit", climber_mass_kg=1000.0, climber_speed_km_h=500.0, duration_h=93.5,
                transit_end_h=69.5, drive_work_GJ=48.45)
    return pd.DataFrame([
        dict(base, path="x/free.nc", control_actuator="none", control_gain=math.nan, peak_dynamic_km=2.4,
             residual_amplitude_km=2.0, amplitude_end_km=1.9),
        dict(base, path="x/anchor.nc", control_actuator="anchor", control_gain=0.178, peak_dynamic_km=0.8,
             residual_amplitude_km=0.2, amplitude_end_km=0.001, peak_stroke_km=1.9, peak_rate_m_s=0.5,
             peak_power_kW=26.0, actuator_work_GJ=-0.01),
        dict(base, path="x/counterweight.nc", control_actuator="counterweight", control_gain=1.85,
             peak_dynamic_km=1.2, residual_amplitude_km=0.3, amplitude_end_km=0.002, peak_stroke_km=3.0,
             peak_rate_m_s=0.8, peak_power_kW=138.0, actuator_work_GJ=-0.006),
    ])


def test_table_and_comparisons_from_the_rows():
    text = "\n\n".join(transit_section(_rows()))
    assert "### During a climber transit" in text and "run 24 h past its arrival at 69.5 h" in text
    assert "| anchor | anchor | 0.178 | 0.800 | 0.200 | 0.0010 |" in text
    assert "The anchor leaves 10 % of the free run's oscillation after the arrival (0.2 km against 2 km" in text
    assert "The counterweight leaves 15 %" in text


def test_missing_case_or_free_run_says_not_computed():
    assert "Not computed" in transit_section(pd.DataFrame({"case": ["control_offset"]}))[-1]
    rows = _rows()
    assert "Not computed" in transit_section(rows[rows.control_actuator != "none"])[-1]
