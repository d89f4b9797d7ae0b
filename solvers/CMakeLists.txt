# hipbot::solvers — OT problems, the shared evaluator, the solver interface, registry, backends.
# Knows matrices and optimisation only.
hipbot_module(solvers SOURCES
  status.cc
  ot_problem.cc
  solver_options.cc
  objective.cc
  solver.cc
  solver_registry.cc
  sinkhorn.cc
  builtin_solvers.cc
  random_problems.cc
  entropic_dual.cc
  cross_entropy.cc
  cem_uot.cc
)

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
if(HIPBOT_HAVE_NLOPT)
  target_sources(hipbot_solvers PRIVATE nlopt_dual.cc)
  target_link_libraries(hipbot_solvers PRIVATE NLopt::nlopt)
  target_compile_definitions(hipbot_solvers PRIVATE HIPBOT_HAVE_NLOPT)
endif()
if(HIPBOT_HAVE_CERES)
  target_sources(hipbot_solvers PRIVATE ceres_dual.cc)
  target_link_libraries(hipbot_solvers PRIVATE Ceres::ceres)
  target_compile_definitions(hipbot_solvers PRIVATE HIPBOT_HAVE_CERES)
endif()
if(HIPBOT_HAVE_CHOLMOD)
  target_sources(hipbot_solvers PRIVATE newton_cholmod.cc)
  target_link_libraries(hipbot_solvers PRIVATE CHOLMOD::CHOLMOD)
  target_compile_definitions(hipbot_solvers PRIVATE HIPBOT_HAVE_CHOLMOD)
endif()
if(HIPBOT_HAVE_LEMON AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 reports a false -Wmaybe-uninitialized inside LEMON's SmartDigraph containers.
  set_source_files_properties(exact_lp.cc PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
