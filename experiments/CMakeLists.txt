# hipbot::experiments — drives everything: the JSON solve format, comparisons, the command line.
hipbot_module(experiments
  SOURCES
    solve_json.cc
    solver_comparison.cc
    agreement.cc
    build_info.cc
    config_tree.cc
    run_spec.cc
    sweep.cc
  PUBLIC_DEPS hipbot::solvers hipbot::blending hipbot::envs
  PRIVATE_DEPS yaml-cpp
)
# nlohmann's JSON is part of the sweep API (experiments/sweep.h).
target_link_libraries(hipbot_experiments PUBLIC nlohmann_json::nlohmann_json)
# The binary's version and commit, rewritten at every build when they changed (build_info.h):
# `hipbot --version` and the results' meta.json name what the binary was built from.
set(HIPBOT_VERSION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/hipbot_version.h)
add_custom_target(hipbot_version_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUT=${HIPBOT_VERSION_HEADER} -P ${PROJECT_SOURCE_DIR}/cmake/HipbotVersion.cmake
  BYPRODUCTS ${HIPBOT_VERSION_HEADER}
  COMMENT "hipbot version and commit")
add_dependencies(hipbot_experiments hipbot_version_header)
target_include_directories(hipbot_experiments PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

add_executable(hipbot main.cc
  cli/solve_command.cc cli/solvers_command.cc cli/compare_command.cc cli/run_command.cc
  cli/worlds_command.cc cli/blenders_command.cc cli/config_command.cc cli/experiment_command.cc
  cli/agree_command.cc cli/report_command.cc cli/merge_command.cc cli/schema_listing.cc)
target_link_libraries(hipbot PRIVATE hipbot::experiments nlohmann_json::nlohmann_json CLI11::CLI11)
hipbot_target_defaults(hipbot)
