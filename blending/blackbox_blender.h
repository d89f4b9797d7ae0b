#pragma once
// A third hierarchical baseline beside HiPBOT and HiPBI: no cost matrix and no sampling; z = log
// beta is optimised directly on blended_cost by a derivative-free NLopt algorithm, BOBYQA
// (quadratic models, bounds) or COBYLA (linear models), within BlenderOptions'
// blackbox_evaluations. Bounds z in [blackbox_lower_log, 0]: blended_cost is invariant to
// scaling the whole of beta, so capping it at 1 loses nothing. All n x m temperatures are
// variables. Each plan starts from the beta in force.
// time_limit_s is NLopt's maxtime; hitting it reports PlanOutcome::kLimited.

#include "blending/blenders.h"

namespace hipbot::blending {

class BlackboxBlender final : public Blender {
 public:
  explicit BlackboxBlender(BlenderOptions options);
  Eigen::MatrixXd plan(const PlanningProblem& problem, const Eigen::MatrixXd& current) override;
  const PlanReport& last_report() const override { return report_; }
  double last_cost() const { return last_cost_; }
  int last_evaluations() const { return last_evaluations_; }

 private:
  BlenderOptions options_;
  double last_cost_ = 0.0;
  int last_evaluations_ = 0;
  PlanReport report_;
};

}  // namespace hipbot::blending
