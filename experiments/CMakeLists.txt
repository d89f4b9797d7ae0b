# hipbot::experiments — drives everything: the JSON solve format, comparisons, the command line.
hipbot_module(experiments
  SOURCES
    solve_json.cc
    solver_comparison.cc
    agreement.cc
    config_tree.cc
    run_spec.cc
    sweep.cc
  PUBLIC_DEPS hipbot::solvers hipbot::blending hipbot::envs
  PRIVATE_DEPS yaml-cpp
)
# nlohmann's JSON is part of the sweep API (experiments/sweep.h).
target_link_libraries(hipbot_experiments PUBLIC nlohmann_json::nlohmann_json)
# Results carry the commit they were made with (as of the last configure).
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE HIPBOT_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT HIPBOT_GIT_COMMIT)
  set(HIPBOT_GIT_COMMIT unknown)
endif()
set_source_files_properties(sweep.cc PROPERTIES COMPILE_DEFINITIONS
  "HIPBOT_GIT_COMMIT=\"${HIPBOT_GIT_COMMIT}\";HIPBOT_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")

add_executable(hipbot main.cc)
target_link_libraries(hipbot PRIVATE hipbot::experiments nlohmann_json::nlohmann_json CLI11::CLI11)
hipbot_target_defaults(hipbot)
