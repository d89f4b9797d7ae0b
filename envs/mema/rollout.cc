#include "envs/mema/rollout.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hipbot::envs {

std::array<double, kArms> MemaRolloutEvaluator::rollout(const MemaWorld& world, const Eigen::MatrixXd& beta,
                                                        const solvers::SolveClock* clock) const {
  DualArmKinematics kinematics = world.kinematics();
  DualArmVector q = world.q(), qd = world.qd();
  MemaScene scene = scene_of(world);
  const double dt = params_.rollout_dt;
  const double inv_two_l2 = 1.0 / (2.0 * params_.collision_length * params_.collision_length);
  std::array<double, kArms> cost{0.0, 0.0};
  for (int t = 1; t <= params_.horizon; ++t) {
    if (clock != nullptr && clock->expired()) {
      constexpr double kCut = std::numeric_limits<double>::infinity();
      return {kCut, kCut};
    }
    integrate_dual_arm(kinematics.model(), dt,
                             bank_.action(beta, kinematics, q, qd, scene, params_.combination), q, qd);
    move_obstacle(scene.obstacle, dt, world.obstacle_centre_z(), world.config().obstacle_travel);
    for (int arm = 0; arm < kArms; ++arm) scene.references[arm] = world.reference(arm, world.time() + t * dt);
    kinematics.evaluate(q, qd);
    for (int arm = 0; arm < kArms; ++arm) {
      const double gap = std::max(arm_clearance(kinematics, arm, scene.obstacle), 0.0);
      cost[arm] += params_.tracking_weight * (kinematics.tcp(arm).position - scene.references[arm].position).norm() +
                   params_.collision_weight * std::exp(-gap * gap * inv_two_l2);
    }
  }
  for (double& c : cost) c /= params_.horizon;
  return cost;
}

Eigen::MatrixXd MemaRolloutEvaluator::cost_matrix(const MemaWorld& world, const Eigen::MatrixXd& current_beta,
                                                  const solvers::SolveClock* clock) const {
  Eigen::MatrixXd C(kMemaExperts, kArms);
  Eigen::MatrixXd beta = current_beta;
  for (int arm = 0; arm < kArms; ++arm) {
    for (int i = 0; i < kMemaExperts; ++i) {
      beta.col(arm).setZero();
      beta(i, arm) = 1.0;
      C(i, arm) = rollout(world, beta, clock)[arm];
      if (std::isinf(C(i, arm))) return {};  // cut by the clock
    }
    beta.col(arm) = current_beta.col(arm);
  }
  return C;
}

double MemaRolloutEvaluator::blended_cost(const MemaWorld& world, const Eigen::MatrixXd& beta,
                                          const solvers::SolveClock* clock) const {
  const std::array<double, kArms> cost = rollout(world, beta, clock);
  return cost[0] + cost[1];
}

}  // namespace hipbot::envs
