# hipbot::solvers — OT problems, the shared evaluator, the solver interface, registry, backends.
# Knows matrices and optimisation only.
add_library(hipbot_solvers
  status.cc
  ot_problem.cc
  solver_options.cc
  objective.cc
  solver.cc
  solver_registry.cc
  sinkhorn.cc
  builtin_solvers.cc
  random_problems.cc
)
add_library(hipbot::solvers ALIAS hipbot_solvers)
set_target_properties(hipbot_solvers PROPERTIES EXPORT_NAME solvers OUTPUT_NAME hipbot_solvers)
target_include_directories(hipbot_solvers PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/hipbot>)
target_link_libraries(hipbot_solvers PUBLIC Eigen3::Eigen)
# Eigen's allocation and alignment depend on the SIMD flags of each translation unit; fixing the
# maximum alignment for hipbot and every consumer keeps one ABI whatever -march they use
# (without it, a consumer built without AVX frees hipbot's matrices wrongly).
target_compile_definitions(hipbot_solvers PUBLIC EIGEN_MAX_ALIGN_BYTES=32)
hipbot_target_defaults(hipbot_solvers)

if(HIPBOT_HAVE_LEMON)
  target_sources(hipbot_solvers PRIVATE exact_lp.cc)
  target_include_directories(hipbot_solvers SYSTEM PRIVATE ${LEMON_INCLUDE_DIR})
  target_compile_definitions(hipbot_solvers PRIVATE HIPBOT_HAVE_LEMON)
endif()
if(HIPBOT_HAVE_IPOPT)
  target_sources(hipbot_solvers PRIVATE ipopt_uot.cc)
  target_link_libraries(hipbot_solvers PRIVATE PkgConfig::IPOPT)
  target_compile_definitions(hipbot_solvers PRIVATE HIPBOT_HAVE_IPOPT)
endif()
if(HIPBOT_HAVE_LEMON AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 reports a false -Wmaybe-uninitialized inside LEMON's SmartDigraph containers.
  set_source_files_properties(exact_lp.cc PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
