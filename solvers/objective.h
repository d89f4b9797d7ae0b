#pragma once
// The one evaluator every solver's result is scored with (objective and residuals as defined in
// ot_problem.h). Solvers never report their own objective: solve() calls evaluate_plan().

#include <Eigen/Core>
#include <optional>

#include "solvers/ot_problem.h"

namespace hipbot::solvers {

struct PlanEvaluation {
  // <P, C>
  double transport_cost = 0.0;
  // The full objective of ot_problem.h for the problem's class: entropy term reg sum P(log P - 1)
  // (dropped at reg = 0), KL terms (dropped on an infinite side). For the LP: <P, C>.
  double objective = 0.0;
  // First-order optimality in units of reg:
  // The entropic residuals run over the entries P_ij >= DBL_MIN (2.2e-308): a subnormal entry
  // has lost significant bits, so its logarithm cannot show stationarity (it carries no mass
  // the objective can see either).
  //  - unbalanced: max over those P_ij of
  //      |C_ij + reg log P_ij + reg_m_a log(r_i / a_i) + reg_m_b log(c_j / b_j)| / reg,
  //    with r = P 1, c = P^T 1 (no potentials needed);
  //  - both entropic classes: an entry below DBL_MIN where stationarity predicts one above
  //    2^52 DBL_MIN (~1e-292) is a wrong zero and counts by how far its predicted log lies above
  //    that (objective.cc); in rows and columns whose stationarity term is finite;
  //  - balanced entropic: max over those P_ij of |C_ij + reg log P_ij - f_i - g_j| / reg, from the
  //    result's potentials;
  //  - exact LP: max(dual infeasibility max_ij (f_i + g_j - C_ij)+, complementary slackness
  //    max over P_ij > 0 of |C_ij - f_i - g_j|) / max(1, max |C|).
  // Empty when the potentials it needs are missing.
  std::optional<double> optimality_residual;
  // (||P 1 - a||_1 + ||P^T 1 - b||_1) / sum(a): feasibility for balanced problems, and how far
  // an unbalanced plan's marginals are from the priors.
  double marginal_residual = 0.0;
  // The rounding a residual read from this plan carries: an entry formed as exp(x) in double
  // precision is off by up to |x| eps relatively, so neither residual can be trusted below
  // 4 eps max |log P_ij| (over the normal entries; 0 for the exact LP), times
  // 1 + (reg_m_a + reg_m_b) / reg (finite sides) for the unbalanced one, whose
  // reg_m log(r_i / a_i) / reg terms scale the marginals' rounding by reg_m / reg. Balanced at
  // reg 1e-3 with costs near 2: ~2e-12; unbalanced at reg 1e-3, reg_m 1: ~1e-9.
  double residual_rounding = 0.0;
};

// The residual SolverOptions::tol applies to (marginal_residual when balanced, else
// optimality_residual; inf when that is missing), within tol up to the plan's rounding:
// what `converged` promises of every exact backend (Solver::solve checks it).
bool meets_tol(const OtProblem& problem, const PlanEvaluation& evaluation, double tol);
double tol_residual(const OtProblem& problem, const PlanEvaluation& evaluation);

// `plan` must be n x m, finite and nonnegative; `potentials` may be null or have the problem's
// sizes.
PlanEvaluation evaluate_plan(const OtProblem& problem, const Eigen::MatrixXd& plan,
                             const Potentials* potentials);

// PlanEvaluation::objective alone, for solvers that score many candidate plans (cem_uot).
double plan_objective(const OtProblem& problem, const Eigen::MatrixXd& plan);

// KLt(w || z) of ot_problem.h; +inf when some w_k > 0 has z_k = 0.
double generalized_kl(const Eigen::VectorXd& w, const Eigen::VectorXd& z);

}  // namespace hipbot::solvers
