"""Numbers published in the thesis and the literature it cites, with their source.

Used by the tables and the reproduction report to put the published value beside ours. Units: t, km, h, kN.
"""
from __future__ import annotations

STATION_MASS_T = [50.0, 100.0, 200.0, 300.0, 400.0, 500.0]

# Table 4.1 (period of station oscillation vs m_s), Table 4.2 (amplitude), Table 4.4 (A_c column)
TABLE_4_1_PERIOD_H = dict(zip(STATION_MASS_T, [4.53, 4.61, 4.80, 5.00, 5.27, 5.33]))
TABLE_4_2_AMPLITUDE_KM = dict(zip(STATION_MASS_T, [2.2, 2.3, 2.65, 3.0, 3.4, 3.85]))
TABLE_4_4_CW_AMPLITUDE_KM = dict(zip(STATION_MASS_T, [2.0, 2.25, 2.65, 3.0, 3.45, 3.95]))

# Table 4.4, counterweight rows (m_s = 200 t): m_c (t) -> (T_s h, A_s km, A_c km); scale = m_c / 330 t
COUNTERWEIGHT_ROWS = {
    300.0: (4.80, 90.0, 90.0),
    313.5: (4.80, 52.0, 51.0),
    346.5: (4.87, 47.0, 47.0),
    360.0: (4.90, 87.0, 88.0),
}
NOMINAL_COUNTERWEIGHT_T = 330.0

# Table 4.3: climber mass (kg) at d_e = 20000 km, m_s = 200 t -> A_s (km)
TABLE_4_3_AMPLITUDE_KM = {100.0: 2.65, 500.0: 3.35, 1000.0: 4.15}

# Section 4.7 / Fig. 4.14: start 40 km above GEO, m_s = 200 t
OFFSET_START_KM = 40.0
OFFSET_MAX_ABOVE_KM = 42.0
OFFSET_MAX_BELOW_KM = 50.0
OFFSET_AMPLITUDE_KM = 46.0

# Section 4.1 / Figs. 4.1-4.2: m_s = 50 t, upper-ribbon amplitude about 0.075 km
UPPER_AMPLITUDE_50T_KM = 0.075

# Chapter 2 design numbers
DESIGN = {
    "counterweight_mass_t": 330.0,  # 2.2.2 "about 330 tons" for L = 100000 km
    "ribbon_mass_t": 990.0,  # 2.2.4 "about 990 tons"
    "taper_ratio": 6.0,  # 2.2.1 "about 6"
    "tension_geo_kN": 350.0,  # 2.2.1 "350 kN at the geosynchronous altitude"
    "lower_length_km": 34617.0,  # 2.2.2
    "upper_length_km": 62001.0,  # 2.2.2
}
COUNTERWEIGHT_144000_KM_T = 50.0  # 2.2.2 "for the total length of about 144,000 km ... about 50 tons"

# Literature: first longitudinal period without a station (thesis 1.2.2, 2.2.1)
FIRST_PERIOD_NO_STATION_H = 5.5  # Pearson (1975); Cohen & Misra (2007)

CONVERGED_N = 5  # section 4.1: "It was found that the system converges by N = 5"
