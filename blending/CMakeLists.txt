# hipbot::blending — joins experts, worlds and solvers: the expert bank of a world, the rollout
# cost-matrix evaluator, blenders (RMPflow, HiPBOT, HiPBI), the controller and episode runner.
find_package(Threads REQUIRED)
hipbot_module(blending
  SOURCES
    agent_blend.cc
    planar_experts.cc
    rollout_evaluator.cc
    blenders.cc
    episode.cc
    thread_pool.cc
  PUBLIC_DEPS hipbot::experts hipbot::envs hipbot::solvers Threads::Threads
)
