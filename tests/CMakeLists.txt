find_package(GTest 1.10 REQUIRED CONFIG)
include(GoogleTest)

function(hipbot_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  hipbot_target_defaults(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

hipbot_test(solvers_test
  solvers/solver_suite_test.cc
  solvers/problem_validation_test.cc
  solvers/objective_test.cc
  solvers/sinkhorn_test.cc
  solvers/exact_lp_test.cc
  solvers/ipopt_uot_test.cc
  solvers/registry_test.cc
)
target_link_libraries(solvers_test PRIVATE hipbot::solvers)

hipbot_test(experiments_test
  experiments/solve_json_test.cc
  experiments/solver_comparison_test.cc
)
target_link_libraries(experiments_test PRIVATE hipbot::experiments nlohmann_json::nlohmann_json)
