#include "blending/blackbox_blender.h"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

namespace hipbot::blending {
namespace {

nlopt_algorithm algorithm_named(const std::string& name) {
  return name == "cobyla" ? NLOPT_LN_COBYLA : NLOPT_LN_BOBYQA;  // validate() admits only these
}

struct BlackboxCall {
  const PlanarRolloutEvaluator& evaluator;
  const PlanningState& state;
  Eigen::MatrixXd beta;
  int evaluations = 0;
};

double blackbox_cost(unsigned n, const double* z, double*, void* data) {
  auto& call = *static_cast<BlackboxCall*>(data);
  ++call.evaluations;
  call.beta.col(0) = Eigen::Map<const Eigen::VectorXd>(z, n).array().exp();
  const double cost = call.evaluator.blended_cost(call.state, call.beta);
  return std::isfinite(cost) ? cost : HUGE_VAL;
}

}  // namespace

BlackboxBlender::BlackboxBlender(const PlanarRolloutEvaluator& evaluator, BlenderOptions options)
    : evaluator_(evaluator), options_(std::move(options)) {
  if (std::string error = validate(options_); !error.empty()) throw std::invalid_argument(error);
}

Eigen::MatrixXd BlackboxBlender::plan(const PlanningState& state, const Eigen::MatrixXd& current) {
  const auto n = static_cast<unsigned>(evaluator_.experts(state));
  std::unique_ptr<nlopt_opt_s, void (*)(nlopt_opt)> optimiser(
      nlopt_create(algorithm_named(options_.blackbox_algorithm), n), nlopt_destroy);
  if (!optimiser) {
    report_ = {PlanOutcome::kFellBack, "NLopt could not create the optimiser"};
    return current;
  }
  BlackboxCall call{evaluator_, state, Eigen::MatrixXd::Ones(n, 1)};
  nlopt_set_min_objective(optimiser.get(), blackbox_cost, &call);
  nlopt_set_lower_bounds1(optimiser.get(), options_.blackbox_lower_log);
  nlopt_set_upper_bounds1(optimiser.get(), 0.0);
  nlopt_set_initial_step1(optimiser.get(), options_.blackbox_initial_step);
  nlopt_set_maxeval(optimiser.get(), options_.blackbox_evaluations);
  if (std::isfinite(options_.time_limit_s)) nlopt_set_maxtime(optimiser.get(), options_.time_limit_s);
  // Start from the beta in force (scaled so that its largest entry is 1), inside the bounds.
  std::vector<double> z(n, 0.0);
  if (current.rows() == static_cast<Eigen::Index>(n) && current.cols() >= 1 &&
      current.col(0).maxCoeff() > 0.0) {
    const Eigen::VectorXd scaled = current.col(0) / current.col(0).maxCoeff();
    for (unsigned i = 0; i < n; ++i) {
      z[i] = std::clamp(std::log(std::max(scaled[i], 1e-300)), options_.blackbox_lower_log, 0.0);
    }
  }
  double cost = 0.0;
  const nlopt_result code = nlopt_optimize(optimiser.get(), z.data(), &cost);
  last_evaluations_ = call.evaluations;
  if (code < 0 && code != NLOPT_ROUNDOFF_LIMITED) {
    report_ = {PlanOutcome::kFellBack, std::string("NLopt ") + nlopt_result_to_string(code)};
    return current;
  }
  last_cost_ = cost;
  report_ = code == NLOPT_MAXTIME_REACHED
                ? PlanReport{PlanOutcome::kLimited,
                             "time_limit: " + std::to_string(call.evaluations) + " evaluations"}
                : PlanReport{};
  Eigen::MatrixXd beta(n, 1);
  beta.col(0) = Eigen::Map<const Eigen::VectorXd>(z.data(), n).array().exp();
  return beta;
}

}  // namespace hipbot::blending
