# @package _global_
# Thesis 4.7 / Fig. 4.14: station started about 40 km above its reference position, all velocities zero.
# Initial shape: the static response to a radial point load at the station, scaled to the offset.
name: station_offset
title: "Station started 40 km above GEO, m_s = 200 t"
station:
  mass_t: 200.0
sim:
  initial_station_offset_km: 40.0
  initial_shape: static_load
