# hipbot::experts — Riemannian Motion Policies: task maps, leaf RMPs, pullback and resolve.
hipbot_module(experts SOURCES
  rmp.cc
  distance_field.cc
  task_maps.cc
  leaf_rmps.cc
)
