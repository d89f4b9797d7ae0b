# hipbot::experiments — drives everything: the JSON solve format, comparisons, the command line.
hipbot_module(experiments
  SOURCES
    solve_json.cc
    solver_comparison.cc
    planar_run.cc
    run_config.cc
  PUBLIC_DEPS hipbot::solvers hipbot::blending
  PRIVATE_DEPS nlohmann_json::nlohmann_json yaml-cpp
)

add_executable(hipbot main.cc)
target_link_libraries(hipbot PRIVATE hipbot::experiments nlohmann_json::nlohmann_json CLI11::CLI11)
hipbot_target_defaults(hipbot)
