#include "solvers/sinkhorn.h"
#include "solvers/solver_registry.h"
#ifdef HIPBOT_HAVE_LEMON
#include "solvers/exact_lp.h"
#endif
#ifdef HIPBOT_HAVE_IPOPT
#include "solvers/ipopt_uot.h"
#endif

namespace hipbot::solvers {

void register_builtin_solvers(SolverRegistry& registry) {
  registry.add(std::make_unique<SinkhornSolver>(SinkhornSolver::Variant::kUnbalanced));
  registry.add(std::make_unique<SinkhornSolver>(SinkhornSolver::Variant::kBalanced));
#ifdef HIPBOT_HAVE_LEMON
  registry.add(std::make_unique<ExactLpSolver>());
#else
  registry.add_unavailable("exact_lp", "built without LEMON (Debian package liblemon-dev)");
#endif
#ifdef HIPBOT_HAVE_IPOPT
  registry.add(std::make_unique<IpoptUotSolver>());
#else
  registry.add_unavailable("ipopt_uot", "built without Ipopt (Debian package coinor-libipopt-dev)");
#endif
}

}  // namespace hipbot::solvers
