# hipbot::experiments — drives everything: the JSON solve format, comparisons, the command line.
add_library(hipbot_experiments
  solve_json.cc
  solver_comparison.cc
  planar_run.cc
  run_config.cc
)
add_library(hipbot::experiments ALIAS hipbot_experiments)
set_target_properties(hipbot_experiments PROPERTIES EXPORT_NAME experiments)
target_link_libraries(hipbot_experiments PUBLIC hipbot::solvers hipbot::blending
                      PRIVATE nlohmann_json::nlohmann_json yaml-cpp)
hipbot_target_defaults(hipbot_experiments)

add_executable(hipbot main.cc)
target_link_libraries(hipbot PRIVATE hipbot::experiments nlohmann_json::nlohmann_json CLI11::CLI11)
hipbot_target_defaults(hipbot)
