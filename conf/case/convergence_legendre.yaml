# @package _global_
# Convergence in N of the hierarchical Legendre basis (model.basis=legendre, sepipe.physics.bases), beside
# the thesis' sine basis (case convergence): m_s = 200 t, from rest.
name: convergence_legendre
title: "Convergence in N, Legendre basis, m_s = 200 t"
station:
  mass_t: 200.0
model:
  basis: legendre
sweep:
  key: model.n_modes
  values: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
