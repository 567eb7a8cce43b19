# @package _global_
# Thesis 4.1 / Fig. 4.5: station 200 t, counterweight for equilibrium, start from rest (q = 0), 24 h.
name: baseline
title: "Baseline: m_s = 200 t, from rest"
station:
  mass_t: 200.0
