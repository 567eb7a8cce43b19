# @package _global_
# Thesis 4.5, Table 4.3, Figs. 4.10-4.12: a climber fixed at d_e = 20000 km, m_s = 200 t.
name: climber_mass
title: "Climber-mass sweep at d_e = 20000 km, m_s = 200 t"
station:
  mass_t: 200.0
climber:
  mass_kg: 100.0
  position_km: 20000.0
sweep:
  key: climber.mass_kg
  values: [100.0, 500.0, 1000.0]
