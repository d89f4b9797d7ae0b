#include "solvers/auto_solver.h"

#include <cmath>

#include "solvers/solver_registry.h"

namespace hipbot::solvers {

AutoSolver::AutoSolver(const SolverRegistry& registry)
    : Solver("auto", [] {
        Capabilities caps;
        caps.summary = "picks a backend per problem (class, size, reg) from measured crossovers; says which";
        caps.problem_classes = {ProblemClass::kUnbalancedEntropic, ProblemClass::kBalancedEntropic,
                                ProblemClass::kBalancedExact};
        caps.uses_warm_start = true;
        return caps;
      }()),
      registry_(registry) {}

std::string AutoSolver::choose(const OtProblem& problem, ProblemClass problem_class) const {
  auto available = [&](const char* name) { return registry_.find(name) != nullptr; };
  switch (problem_class) {
    case ProblemClass::kBalancedExact:
      return "exact_lp";  // the only backend for the class; not_available when not built in
    case ProblemClass::kBalancedEntropic:
      return "sinkhorn_balanced";
    case ProblemClass::kUnbalancedEntropic:
      break;
  }
  const bool small_and_sharp = problem.rows() >= 2 && problem.cols() >= 2 &&
                               problem.C.size() <= kNewtonMaxEntries && problem.reg <= kNewtonMaxReg;
  return small_and_sharp && available("newton_cholmod") ? "newton_cholmod" : "sinkhorn_unbalanced";
}

void AutoSolver::do_solve(const OtProblem& problem, const SolverOptions& options, const SolveClock& clock,
                          OtResult& result) const {
  const std::string chosen = choose(problem, *problem.classify(nullptr));
  SolverOptions delegated = options;
  if (std::isfinite(options.time_limit_s)) {
    delegated.time_limit_s = options.time_limit_s - clock.elapsed_s();
    if (delegated.time_limit_s <= 0.0) {
      result.status = Status::kTimeLimit;
      result.message = "time_limit: no time left to start " + chosen;
      return;
    }
  }
  OtResult inner = registry_.solve(chosen, problem, delegated);
  result.plan = std::move(inner.plan);
  result.potentials = std::move(inner.potentials);
  result.status = inner.status;
  result.iterations = inner.iterations;
  result.trace = std::move(inner.trace);
  // Refusals keep their "field: reason" form.
  result.message = inner.status == Status::kInvalidInput ? inner.message + " (auto chose " + chosen + ")"
                                                         : "auto used " + chosen + ": " + inner.message;
}

}  // namespace hipbot::solvers
