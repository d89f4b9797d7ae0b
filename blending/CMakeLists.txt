# hipbot::blending — joins experts, worlds and solvers: the expert bank of a world, the rollout
# cost-matrix evaluator, blenders (RMPflow, HiPBOT, HiPBI), the controller and episode runner.
add_library(hipbot_blending
  agent_blend.cc
  planar_experts.cc
  rollout_evaluator.cc
  blenders.cc
  episode.cc
  thread_pool.cc
)
add_library(hipbot::blending ALIAS hipbot_blending)
set_target_properties(hipbot_blending PROPERTIES EXPORT_NAME blending)
target_include_directories(hipbot_blending PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/hipbot>)
find_package(Threads REQUIRED)
target_link_libraries(hipbot_blending PUBLIC hipbot::experts hipbot::envs hipbot::solvers Threads::Threads)
hipbot_target_defaults(hipbot_blending)
