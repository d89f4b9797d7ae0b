#include "solvers/objective.h"

#include <algorithm>
#include <cmath>

namespace hipbot::solvers {

double generalized_kl(const Eigen::VectorXd& w, const Eigen::VectorXd& z) {
  double sum = 0.0;
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    if (w[k] > 0.0) {
      if (z[k] <= 0.0) return kInf;
      sum += w[k] * std::log(w[k] / z[k]) - w[k] + z[k];
    } else {
      sum += z[k];
    }
  }
  return sum;
}

PlanEvaluation evaluate_plan(const OtProblem& problem, const Eigen::MatrixXd& plan,
                             const Potentials* potentials) {
  const Eigen::MatrixXd& C = problem.C;
  const double reg = problem.reg;
  const Eigen::VectorXd r = plan.rowwise().sum();
  const Eigen::VectorXd c = plan.colwise().sum().transpose();

  PlanEvaluation eval;
  eval.transport_cost = plan.cwiseProduct(C).sum();
  eval.marginal_residual =
      ((r - problem.a).lpNorm<1>() + (c - problem.b).lpNorm<1>()) / problem.a.sum();

  double entropy_term = 0.0;
  if (reg > 0.0) {
    for (Eigen::Index j = 0; j < plan.cols(); ++j) {
      for (Eigen::Index i = 0; i < plan.rows(); ++i) {
        const double p = plan(i, j);
        if (p > 0.0) entropy_term += p * (std::log(p) - 1.0);
      }
    }
    entropy_term *= reg;
  }
  eval.objective = eval.transport_cost + entropy_term;
  if (std::isfinite(problem.reg_m_a)) eval.objective += problem.reg_m_a * generalized_kl(r, problem.a);
  if (std::isfinite(problem.reg_m_b)) eval.objective += problem.reg_m_b * generalized_kl(c, problem.b);

  const bool have_potentials = potentials != nullptr && potentials->f.size() == plan.rows() &&
                               potentials->g.size() == plan.cols();
  double worst = 0.0;
  if (reg > 0.0 && !problem.balanced()) {
    for (Eigen::Index j = 0; j < plan.cols(); ++j) {
      const double col_term = problem.reg_m_b * std::log(c[j] / problem.b[j]);
      for (Eigen::Index i = 0; i < plan.rows(); ++i) {
        if (plan(i, j) <= 0.0) continue;
        const double stationarity = C(i, j) + reg * std::log(plan(i, j)) +
                                    problem.reg_m_a * std::log(r[i] / problem.a[i]) + col_term;
        worst = std::max(worst, std::abs(stationarity) / reg);
      }
    }
    eval.optimality_residual = worst;
  } else if (reg > 0.0 && have_potentials) {
    for (Eigen::Index j = 0; j < plan.cols(); ++j) {
      for (Eigen::Index i = 0; i < plan.rows(); ++i) {
        if (plan(i, j) <= 0.0) continue;
        const double stationarity = C(i, j) + reg * std::log(plan(i, j)) -
                                    potentials->f[i] - potentials->g[j];
        worst = std::max(worst, std::abs(stationarity) / reg);
      }
    }
    eval.optimality_residual = worst;
  } else if (reg == 0.0 && have_potentials) {
    for (Eigen::Index j = 0; j < plan.cols(); ++j) {
      for (Eigen::Index i = 0; i < plan.rows(); ++i) {
        // Rows/columns without mass carry -inf potentials and constrain nothing.
        if (problem.a[i] <= 0.0 || problem.b[j] <= 0.0) continue;
        const double reduced_cost = C(i, j) - potentials->f[i] - potentials->g[j];
        worst = std::max(worst, -reduced_cost);
        if (plan(i, j) > 0.0) worst = std::max(worst, std::abs(reduced_cost));
      }
    }
    eval.optimality_residual = worst / std::max(1.0, C.cwiseAbs().maxCoeff());
  }
  return eval;
}

}  // namespace hipbot::solvers
