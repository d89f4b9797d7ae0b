#include "envs/panda/rollout.h"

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
  const blending::StepCost step_cost(params_.goal_weight, params_.collision_weight, params_.collision_length);
  double cost = 0.0;
  kinematics.evaluate(q, qd);  // the world's kinematics are at (q, qd) already; kept explicit
  for (int t = 0; t < params_.horizon; ++t) {
    if (clock != nullptr && clock->expired()) return std::numeric_limits<double>::infinity();
    integrate_joints(m, dt, bank_.action(beta, kinematics, q, qd, scene), q, qd);
    for (SphereObstacle& o : scene.obstacles) o.centre += dt * o.velocity;
    kinematics.evaluate(q, qd);
    cost += step_cost((kinematics.tcp().position - scene.target).norm(), clearance(kinematics, scene));
  }
  return cost / params_.horizon;
}

Eigen::MatrixXd PandaRolloutEvaluator::cost_matrix(const PandaWorld& world, const solvers::SolveClock* clock) const {
  return runner_.cost_matrix(kPandaExperts, 1, [&](int i, int) {
    Eigen::Matrix<double, kPandaExperts, 1> alone = Eigen::Matrix<double, kPandaExperts, 1>::Zero();
    alone[i] = 1.0;
    return rollout(world, alone, clock);
  });
}

double PandaRolloutEvaluator::blended_cost(const PandaWorld& world, const Eigen::Ref<const Eigen::VectorXd>& beta,
                                           const solvers::SolveClock* clock) const {
  return rollout(world, beta, clock);
}

}  // namespace hipbot::envs
