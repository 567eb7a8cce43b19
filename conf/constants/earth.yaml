# @package _global_
# The Earth as it turns: the consistent preset with the sidereal day (23.9344696 h, one turn relative to
# the stars), so Omega = 2 pi / 23.9344696 h = 7.2921e-5 rad/s. R_G, g, L01, L02 and m_c are derived as in
# `consistent` (eqs. 2.13, 2.15, 2.16): q = 0 is an exact equilibrium, and R_G comes out 42164.2 km, the
# value the thesis prints. Use it for numbers about the real Earth; `consistent` keeps the thesis' 24 h.
defaults:
  - consistent
  - _self_

constants:
  name: earth
  day_h: 23.9344696      # sidereal day (sepipe.physics.params.SIDEREAL_DAY_H)
