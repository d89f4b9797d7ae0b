# Every dependency comes from Debian's packages. A backend whose package is missing is compiled
# out and reported as unavailable by the registry, except when HIPBOT_REQUIRE_ALL_BACKENDS is on
# (the default under CI=true): then a missing package stops the configure step.
if(DEFINED ENV{CI} AND "$ENV{CI}" STREQUAL "true")
  set(_hipbot_require_default ON)
else()
  set(_hipbot_require_default OFF)
endif()
option(HIPBOT_REQUIRE_ALL_BACKENDS "Fail the configure step if any solver backend is missing"
       ${_hipbot_require_default})

find_package(Eigen3 3.3 REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED CONFIG)
find_package(CLI11 2.1 REQUIRED CONFIG)
find_package(yaml-cpp 0.6 REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)

function(hipbot_backend_missing backend package)
  if(HIPBOT_REQUIRE_ALL_BACKENDS)
    message(FATAL_ERROR "hipbot: backend '${backend}' needs Debian package '${package}', which "
                        "was not found (HIPBOT_REQUIRE_ALL_BACKENDS is ON). "
                        "Run scripts/install_deps.sh.")
  endif()
  message(WARNING "hipbot: backend '${backend}' compiled out: package '${package}' not found")
endfunction()

# ipopt_uot: Debian's Ipopt 3.11 ships pkg-config metadata only; its headers need the cflags
# (-DHAVE_CSTDDEF) or IpTNLP.hpp fails to compile.
pkg_check_modules(IPOPT IMPORTED_TARGET ipopt)
if(IPOPT_FOUND)
  set(HIPBOT_HAVE_IPOPT ON)
else()
  set(HIPBOT_HAVE_IPOPT OFF)
  hipbot_backend_missing(ipopt_uot coinor-libipopt-dev)
endif()

# exact_lp: LEMON's network simplex is header-only; liblemon.a is not needed.
find_path(LEMON_INCLUDE_DIR lemon/network_simplex.h)
if(LEMON_INCLUDE_DIR)
  set(HIPBOT_HAVE_LEMON ON)
else()
  set(HIPBOT_HAVE_LEMON OFF)
  hipbot_backend_missing(exact_lp liblemon-dev)
endif()

# nlopt_dual: NLopt ships a CMake config in Debian (libnlopt-dev).
find_package(NLopt 2.6 CONFIG QUIET)
if(NLopt_FOUND)
  set(HIPBOT_HAVE_NLOPT ON)
else()
  set(HIPBOT_HAVE_NLOPT OFF)
  hipbot_backend_missing(nlopt_dual libnlopt-dev)
endif()

# ceres_dual: Ceres 2.1's config (libceres-dev) finds its own glog, SuiteSparse, ...
find_package(Ceres 2.0 CONFIG QUIET)
if(Ceres_FOUND)
  set(HIPBOT_HAVE_CERES ON)
else()
  set(HIPBOT_HAVE_CERES OFF)
  hipbot_backend_missing(ceres_dual libceres-dev)
endif()

# newton_cholmod: SuiteSparse CHOLMOD (libsuitesparse-dev), through cmake/FindCHOLMOD.cmake.
find_package(CHOLMOD QUIET)
if(CHOLMOD_FOUND)
  set(HIPBOT_HAVE_CHOLMOD ON)
else()
  set(HIPBOT_HAVE_CHOLMOD OFF)
  hipbot_backend_missing(newton_cholmod libsuitesparse-dev)
endif()
