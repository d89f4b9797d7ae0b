#include "blending/blender.h"

namespace hipbot::blending {

PlanResult Blender::plan(const PlanningProblem& problem, const Eigen::MatrixXd& current) {
  const Eigen::Index n = problem.experts(), m = problem.agents();
  PlanResult result;
  if (current.rows() != n || current.cols() != m) {
    result.beta = current;
    result.outcome = PlanOutcome::kFellBack;
    result.message = "current: the beta in force is " + std::to_string(current.rows()) + " x " +
                     std::to_string(current.cols()) + ", the problem has " + std::to_string(n) +
                     " experts x " + std::to_string(m) + " agents";
    return result;
  }
  const solvers::SolveClock clock(context_.time_limit_s);
  do_plan(problem, current, clock, result);
  if (result.outcome == PlanOutcome::kFellBack) {
    result.beta = current;
    return result;
  }
  // What a blender returns is checked, never trusted: a NaN or negative temperature would reach
  // the pseudo-inverse of the blended metric.
  std::string defect;
  if (result.beta.rows() != n || result.beta.cols() != m) {
    defect = "the plan is " + std::to_string(result.beta.rows()) + " x " + std::to_string(result.beta.cols());
  } else if (!result.beta.allFinite()) {
    defect = "the plan has a non-finite temperature";
  } else if ((result.beta.array() < 0.0).any()) {
    defect = "the plan has a negative temperature";
  } else if (!(result.beta.colwise().sum().array() > 0.0).all()) {
    // An agent whose temperatures all vanished has no blend at all (M = 0).
    defect = "the plan gives an agent no temperature above zero";
  }
  if (!defect.empty()) {
    result.message = defect + " (" + result.message + ")";
    result.outcome = PlanOutcome::kFellBack;
    result.beta = current;
  }
  return result;
}

}  // namespace hipbot::blending
