#include "kernel_sinkhorn.h"

#include <cmath>
#include <string>

namespace example {

using hipbot::solvers::BackendOptionReader;
using hipbot::solvers::Capabilities;
using hipbot::solvers::OtProblem;
using hipbot::solvers::OtResult;
using hipbot::solvers::ProblemClass;
using hipbot::solvers::SolveClock;
using hipbot::solvers::SolverOptions;
using hipbot::solvers::Status;

KernelSinkhorn::KernelSinkhorn()
    : Solver("example_kernel_sinkhorn", [] {
        Capabilities caps;
        caps.summary = "example: textbook kernel-domain Sinkhorn (balanced)";
        caps.problem_classes = {ProblemClass::kBalancedEntropic};
        return caps;
      }()) {}

// solve() has validated the problem, checked its class and removed zero-mass rows and columns;
// it will also score the plan with the shared evaluator. This only iterates.
void KernelSinkhorn::do_solve(const OtProblem& problem, const SolverOptions& options,
                              const SolveClock& clock, OtResult& result) const {
  BackendOptionReader reader(options, name());  // no options: unknown keys are refused
  if (!accept_backend_options(reader, result)) return;
  // std::exp, not Eigen's vectorised exp: Eigen clamps arguments below about -709 to e^-709
  // instead of returning 0, which would turn an underflowing kernel into a uniform one and let
  // the iteration "converge" to a wrong plan.
  const Eigen::MatrixXd K =
      (-problem.C / problem.reg).unaryExpr([](double x) { return std::exp(x); });
  Eigen::VectorXd u = Eigen::VectorXd::Ones(problem.rows()), v = Eigen::VectorXd::Ones(problem.cols());
  result.status = Status::kIterationLimit;
  for (result.iterations = 1; result.iterations <= options.max_iter; ++result.iterations) {
    u = problem.a.cwiseQuotient(K * v);
    v = problem.b.cwiseQuotient(K.transpose() * u);
    if (!u.allFinite() || !v.allFinite()) {
      result.status = Status::kNumericalFailure;
      result.message = "exp(-C / reg) underflows: use sinkhorn_balanced (log domain)";
      return;
    }
    // After the v update the columns are exact; the rows carry the error.
    const double residual = (u.asDiagonal() * K * v - problem.a).lpNorm<1>() / problem.a.sum();
    if (residual <= options.tol) {
      result.status = Status::kConverged;
      break;
    }
    if (clock.expired()) {
      result.status = Status::kTimeLimit;
      break;
    }
  }
  result.message = std::string(to_string(result.status)) + " after " +
                   std::to_string(result.iterations) + " iterations";
  result.plan = u.asDiagonal() * K * v.asDiagonal();
  result.potentials.f = problem.reg * u.array().log();
  result.potentials.g = problem.reg * v.array().log();
}

}  // namespace example
