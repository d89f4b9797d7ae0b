find_package(benchmark REQUIRED CONFIG)
add_executable(solvers_bench solvers_bench.cc)
target_link_libraries(solvers_bench PRIVATE hipbot::solvers benchmark::benchmark)
hipbot_target_defaults(solvers_bench)
if(HIPBOT_BUILD_TESTS)
  # Benchmarks are not tests: ctest runs a tiny smoke run of each, to keep them building and running.
  add_test(NAME solvers_bench_smoke
           COMMAND solvers_bench --benchmark_filter=Tiny|Sweeps/100/|Convergence/100$|ExactLp/100$
                   --benchmark_min_time=0.01)
endif()

# Which unbalanced solver wins where: time to residual 1e-9 over sizes and reg (BENCHMARKS.md).
add_executable(uot_solver_table uot_solver_table.cc)
target_link_libraries(uot_solver_table PRIVATE hipbot::solvers)
hipbot_target_defaults(uot_solver_table)
if(HIPBOT_BUILD_TESTS)
  add_test(NAME uot_solver_table_smoke COMMAND uot_solver_table --sizes 8x1 --regs 0.1 --time-limit 5)
  set_tests_properties(uot_solver_table_smoke PROPERTIES PASS_REGULAR_EXPRESSION "newton_cholmod")
endif()
