# @package _global_
# Self-consistent constants: R_G, g, L01, L02 and m_c are derived (eqs. 2.13, 2.15, 2.16), so the
# reference configuration q = 0 is an exact static equilibrium.
constants:
  name: consistent
  earth_radius_km: 6378.0
  mu_km3_s2: 398600.44
  day_h: 24.0            # Omega = 2 pi rad / 24 h (thesis 2.1)
  geo_radius_km: null    # (mu / Omega^2)^(1/3) = 42241.1 km
  gravity_m_s2: null     # mu / R^2 = 9.7986 m/s^2
  char_height_km: 2750.0
  area_max_mm2: 10.0
  youngs_modulus_gpa: 1000.0
  prestrain: 0.035
ribbon:
  length_km: 100000.0
  lower_length_km: null  # eq. 2.15
  upper_length_km: null  # eq. 2.16
counterweight:
  mass_t: null           # eq. 2.13
