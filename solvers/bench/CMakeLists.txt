add_executable(solvers_bench bench.cc)
