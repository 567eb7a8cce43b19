# @package _global_
# The finite-element cross-check of the convergence study, m_s = 200 t, from rest.
name: convergence_fem
title: "Convergence in elements, linear FEM, m_s = 200 t"
station:
  mass_t: 200.0
model:
  method: fem
  n_elements: 25
sweep:
  key: model.n_elements
  values: [25, 50, 100, 200]
