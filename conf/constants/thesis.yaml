# @package _global_
# The numbers as printed in the thesis (sections 2.2, 4.1); standard values where it prints none.
# They are not mutually consistent: R_G = 42164 km is the sidereal-day radius while Omega = 2 pi / 24 h,
# L01 = 34617 km does not follow from eq. 2.15, and 330 t is not eq. 2.13 for these lengths.
constants:
  name: thesis
  earth_radius_km: 6378.0
  mu_km3_s2: 398600.44
  day_h: 24.0
  geo_radius_km: 42164.0
  gravity_m_s2: 9.81
  char_height_km: 2750.0
  area_max_mm2: 10.0
  youngs_modulus_gpa: 1000.0
  prestrain: 0.035
ribbon:
  length_km: 100000.0
  lower_length_km: 34617.0
  upper_length_km: 62001.0
counterweight:
  mass_t: 330.0
