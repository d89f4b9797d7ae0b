#include "blending/blackbox_blender.h"

#include <nlopt.h>

#include <cmath>
#include <memory>
#include <stdexcept>

namespace hipbot::blending {
namespace {

nlopt_algorithm algorithm_named(const std::string& name) {
  return name == "cobyla" ? NLOPT_LN_COBYLA : NLOPT_LN_BOBYQA;  // validate() admits only these
}

struct BlackboxCall {
  const PlanningProblem& problem;
  Eigen::MatrixXd beta;  // column-major, as z
  int evaluations = 0;
};

double blackbox_cost(unsigned, const double* z, double*, void* data) {
  auto& call = *static_cast<BlackboxCall*>(data);
  ++call.evaluations;
  call.beta = Eigen::Map<const Eigen::MatrixXd>(z, call.beta.rows(), call.beta.cols()).array().exp();
  const double cost = call.problem.blended_cost(call.beta);
  return std::isfinite(cost) ? cost : HUGE_VAL;
}

}  // namespace

BlackboxBlender::BlackboxBlender(BlenderOptions options) : options_(std::move(options)) {
  if (std::string error = validate(options_); !error.empty()) throw std::invalid_argument(error);
}

Eigen::MatrixXd BlackboxBlender::plan(const PlanningProblem& problem, const Eigen::MatrixXd& current) {
  const Eigen::Index rows = problem.experts(), cols = problem.agents();
  const auto n = static_cast<unsigned>(rows * cols);
  std::unique_ptr<nlopt_opt_s, void (*)(nlopt_opt)> optimiser(
      nlopt_create(algorithm_named(options_.blackbox_algorithm), n), nlopt_destroy);
  if (!optimiser) {
    report_ = {PlanOutcome::kFellBack, "NLopt could not create the optimiser"};
    return current;
  }
  BlackboxCall call{problem, Eigen::MatrixXd::Ones(rows, cols)};
  nlopt_set_min_objective(optimiser.get(), blackbox_cost, &call);
  nlopt_set_lower_bounds1(optimiser.get(), options_.blackbox_lower_log);
  nlopt_set_upper_bounds1(optimiser.get(), 0.0);
  nlopt_set_initial_step1(optimiser.get(), options_.blackbox_initial_step);
  nlopt_set_maxeval(optimiser.get(), options_.blackbox_evaluations);
  if (std::isfinite(options_.time_limit_s)) nlopt_set_maxtime(optimiser.get(), options_.time_limit_s);
  // Start from the beta in force (scaled so that its largest entry is 1), inside the bounds.
  Eigen::MatrixXd z = Eigen::MatrixXd::Zero(rows, cols);
  if (current.rows() == rows && current.cols() == cols && current.maxCoeff() > 0.0) {
    z = (current / current.maxCoeff())
            .array()
            .max(1e-300)
            .log()
            .max(options_.blackbox_lower_log)
            .min(0.0)
            .matrix();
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
  return z.array().exp().matrix();
}

}  // namespace hipbot::blending
