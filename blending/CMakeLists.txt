# hipbot::blending — joins experts, worlds and solvers: the expert bank of a world, the rollout
# cost-matrix evaluator, blenders (RMPflow, HiPBOT, HiPBI, NLopt black box), the controller and episode runner.
find_package(Threads REQUIRED)
hipbot_module(blending
  SOURCES
    agent_blend.cc
    planar_experts.cc
    rollout_evaluator.cc
    blenders.cc
    planar_episode.cc
    control_loop.cc
    panda_episode.cc
    panda_experts.cc
    panda_rollout.cc
    mema_experts.cc
    mema_rollout.cc
    mema_episode.cc
    thread_pool.cc
  PUBLIC_DEPS hipbot::experts hipbot::envs hipbot::solvers Threads::Threads
)
if(HIPBOT_HAVE_NLOPT)
  target_sources(hipbot_blending PRIVATE blackbox_blender.cc)
  target_link_libraries(hipbot_blending PRIVATE NLopt::nlopt)
  target_compile_definitions(hipbot_blending PRIVATE HIPBOT_HAVE_NLOPT)
endif()
