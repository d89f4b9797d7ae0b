#pragma once
// A third hierarchical baseline beside HiPBOT and HiPBI: no cost matrix and no sampling; z = log
// beta is optimised directly on blended_cost by a derivative-free NLopt algorithm, BOBYQA
// (quadratic models, bounds) or COBYLA (linear models), within BlenderOptions'
// blackbox_evaluations. Bounds z in [blackbox_lower_log, 0]: blended_cost is invariant to
// scaling beta, so fixing the top loses nothing. Each plan starts from the beta in force.
// time_limit_s is NLopt's maxtime; hitting it reports PlanOutcome::kLimited.

#include "blending/blenders.h"

namespace hipbot::blending {

class BlackboxBlender final : public Blender {
 public:
  BlackboxBlender(const PlanarRolloutEvaluator& evaluator, BlenderOptions options);
  Eigen::MatrixXd plan(const PlanningState& state, const Eigen::MatrixXd& current) override;
  const PlanReport& last_report() const override { return report_; }
  double last_cost() const { return last_cost_; }
  int last_evaluations() const { return last_evaluations_; }

 private:
  const PlanarRolloutEvaluator& evaluator_;
  BlenderOptions options_;
  double last_cost_ = 0.0;
  int last_evaluations_ = 0;
  PlanReport report_;
};

}  // namespace hipbot::blending
