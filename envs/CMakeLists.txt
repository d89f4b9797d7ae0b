# hipbot::envs — worlds and robots: state, dynamics, obstacles and their motion, signed distances.
add_library(hipbot_envs planar_world.cc)
add_library(hipbot::envs ALIAS hipbot_envs)
set_target_properties(hipbot_envs PROPERTIES EXPORT_NAME envs)
target_include_directories(hipbot_envs PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/hipbot>)
target_link_libraries(hipbot_envs PUBLIC Eigen3::Eigen)
target_compile_definitions(hipbot_envs PUBLIC EIGEN_MAX_ALIGN_BYTES=32)
hipbot_target_defaults(hipbot_envs)
