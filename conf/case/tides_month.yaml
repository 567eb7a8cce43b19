# @package _global_
# Issue 22, item 3: the 200 t-station elevator (earth preset: the sidereal day, so the frame turns with the real
# Earth) under the Moon's and the Sun's tides for a lunar month, in the plane and out of it, started from its
# equilibrium in the tide frozen at the epoch. The excursions of the station and the counterweight in each
# direction, and the amplitude at each tidal line a month separates (M2, S2, K1, O1, N2, Q1, M3, M1; P1 and K2
# blend into K1 and S2), converged in N (the sweep; legendre_log, the basis the planar study found converged).
name: tides_month
title: "Tides: the Moon and the Sun for a lunar month, in and out of the plane"
station:
  mass_t: 200.0
model:
  dynamics: planar
  out_of_plane: true
  basis: legendre_log
  n_modes: 8
environment:
  moon: true
  sun: true
sim:
  initial: equilibrium
  duration_h: 720.0
  output_step_min: 30.0
sweep:
  key: model.n_modes
  values: [8, 12]
