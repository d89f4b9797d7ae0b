#include "envs/panda/rollout.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hipbot::envs {

double PandaRolloutEvaluator::clearance(const PandaKinematics& kinematics, const PandaScene& scene) {
  return robot_clearance(kinematics, scene.boxes, scene.obstacles, scene.floor_z);
}

double PandaRolloutEvaluator::rollout(const PandaWorld& world, const Eigen::Ref<const Eigen::VectorXd>& beta,
                                      const solvers::SolveClock* clock) const {
  PandaKinematics kinematics = world.kinematics();
  PandaScene scene = scene_of(world);
  const PandaModel& m = kinematics.model();
  const double dt = params_.rollout_dt;
  PandaVector q = world.q(), qd = world.qd();
  double cost = 0.0;
  kinematics.evaluate(q, qd);  // the world's kinematics are at (q, qd) already; kept explicit
  for (int t = 0; t < params_.horizon; ++t) {
    if (clock != nullptr && clock->expired()) return std::numeric_limits<double>::infinity();
    integrate_joints(m, dt, bank_.action(beta, kinematics, q, qd, scene), q, qd);
    for (SphereObstacle& o : scene.obstacles) o.centre += dt * o.velocity;
    kinematics.evaluate(q, qd);
    const double gap = std::max(clearance(kinematics, scene), 0.0);
    cost += params_.goal_weight * (kinematics.tcp().position - scene.target).norm() +
            params_.collision_weight *
                std::exp(-gap * gap / (2.0 * params_.collision_length * params_.collision_length));
  }
  return cost / params_.horizon;
}

Eigen::MatrixXd PandaRolloutEvaluator::cost_matrix(const PandaWorld& world, const solvers::SolveClock* clock) const {
  Eigen::MatrixXd C(kPandaExperts, 1);
  Eigen::VectorXd alone = Eigen::VectorXd::Zero(kPandaExperts);
  for (int i = 0; i < kPandaExperts; ++i) {
    alone.setZero();
    alone[i] = 1.0;
    C(i, 0) = rollout(world, alone, clock);
    if (std::isinf(C(i, 0))) return {};  // cut by the clock
  }
  return C;
}

double PandaRolloutEvaluator::blended_cost(const PandaWorld& world, const Eigen::Ref<const Eigen::VectorXd>& beta,
                                           const solvers::SolveClock* clock) const {
  return rollout(world, beta, clock);
}

}  // namespace hipbot::envs
