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
