# hipbot::experts — Riemannian Motion Policies: task maps, leaf RMPs, pullback and resolve.
add_library(hipbot_experts
  rmp.cc
  distance_field.cc
  task_maps.cc
  leaf_rmps.cc
)
add_library(hipbot::experts ALIAS hipbot_experts)
set_target_properties(hipbot_experts PROPERTIES EXPORT_NAME experts)
target_include_directories(hipbot_experts PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/hipbot>)
target_link_libraries(hipbot_experts PUBLIC Eigen3::Eigen)
target_compile_definitions(hipbot_experts PUBLIC EIGEN_MAX_ALIGN_BYTES=32)
hipbot_target_defaults(hipbot_experts)
