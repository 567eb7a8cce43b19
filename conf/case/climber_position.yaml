# @package _global_
# Thesis 4.6 / Fig. 4.13 (eq. 4.6 is analytic) and its suggested future work: a 1000 kg climber below and
# above the station, simulated.
name: climber_position
title: "Climber-position sweep, m_e = 1000 kg, m_s = 200 t"
station:
  mass_t: 200.0
climber:
  mass_kg: 1000.0
  position_km: 5000.0
sweep:
  key: climber.position_km
  values: [5000.0, 10000.0, 20000.0, 30000.0, 40000.0, 60000.0, 80000.0]
