#pragma once
// A user's solver: the textbook kernel-domain Sinkhorn for balanced entropic problems,
// u = a / (K v), v = b / (K^T u) with K = exp(-C / reg). It is the simplest correct backend,
// not a fast or robust one: when exp(-C / reg) underflows it says so (numerical_failure) instead
// of returning a wrong plan; hipbot's sinkhorn_balanced works in the log domain and does not.

#include "solvers/solver.h"

namespace example {

class KernelSinkhorn final : public hipbot::solvers::Solver {
 public:
  KernelSinkhorn();

 private:
  void do_solve(const hipbot::solvers::OtProblem& problem,
                const hipbot::solvers::SolverOptions& options,
                const hipbot::solvers::SolveClock& clock,
                hipbot::solvers::OtResult& result) const override;
};

}  // namespace example
