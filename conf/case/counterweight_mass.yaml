# @package _global_
# Thesis 4.4, Table 4.4, Figs. 4.6-4.9: m_c = 300, 313.5, 346.5, 360 t (330 t nominal), m_s = 200 t.
# The scale multiplies the preset's counterweight (330 t printed, or eq. 2.13).
name: counterweight_mass
title: "Counterweight-mass sweep, m_s = 200 t"
station:
  mass_t: 200.0
counterweight:
  scale: 0.9090909090909091
sweep:
  key: counterweight.scale
  values: [0.9090909090909091, 0.95, 1.05, 1.0909090909090908]
