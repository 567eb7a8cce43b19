# @package _global_
# The thesis preset with its printed equations read literally: the upper-ribbon block of section 3.3
# indexes phi_j(xi_2) with the global j = N+1..2N, so the upper ribbon is described by
# sin((j - 1/2) pi xi_2), j = N+1..2N. This reading reproduces the published periods of Tables 4.1 and 4.4
# (docs/printed_equations.md); it is not the converged physics (use `thesis` or `consistent` for that).
defaults:
  - thesis
  - _self_

constants:
  name: thesis_printed
model:
  upper_basis: printed_index
