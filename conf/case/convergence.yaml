# @package _global_
# Convergence of the assumed modes in N (thesis 4.1: "converges by N = 5"), m_s = 200 t, from rest.
name: convergence
title: "Convergence in N, assumed modes, m_s = 200 t"
station:
  mass_t: 200.0
sweep:
  key: model.n_modes
  values: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
