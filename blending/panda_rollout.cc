#include "blending/panda_rollout.h"

#include <algorithm>
#include <cmath>

namespace hipbot::blending {

double PandaRolloutEvaluator::clearance(const envs::PandaKinematics& kinematics, const PandaScene& scene) {
  const envs::PandaModel& m = kinematics.model();
  const auto& spheres = kinematics.spheres();
  double smallest = std::numeric_limits<double>::infinity();
  for (size_t s = 0; s < spheres.size(); ++s) {
    if (m.spheres[s].link == 0) continue;
    const Eigen::Vector3d& p = spheres[s].position;
    const double r = m.spheres[s].radius;
    smallest = std::min(smallest, p.z() - r - scene.floor_z);
    for (const envs::AxisBox& wall : scene.walls) {
      smallest = std::min(smallest, envs::signed_distance(wall, p, smallest + r) - r);
    }
    for (const envs::SphereObstacle& o : scene.obstacles) {
      smallest = std::min(smallest, (p - o.centre).norm() - r - o.radius);
    }
  }
  for (const auto& [link_a, link_b] : m.self_collision_links) {
    for (size_t a = 0; a < spheres.size(); ++a) {
      if (m.spheres[a].link != link_a) continue;
      for (size_t b = 0; b < spheres.size(); ++b) {
        if (m.spheres[b].link != link_b) continue;
        smallest = std::min(smallest, (spheres[a].position - spheres[b].position).norm() -
                                          m.spheres[a].radius - m.spheres[b].radius);
      }
    }
  }
  return smallest;
}

double PandaRolloutEvaluator::rollout(const envs::PandaWorld& world, const Eigen::VectorXd& beta) const {
  envs::PandaKinematics kinematics = world.kinematics();
  PandaScene scene = scene_of(world);
  const envs::PandaModel& m = kinematics.model();
  const double dt = world.config().dt;
  envs::PandaVector q = world.q(), qd = world.qd();
  double cost = 0.0;
  kinematics.evaluate(q, qd);  // the world's kinematics are at (q, qd) already; kept explicit
  for (int t = 0; t < params_.horizon; ++t) {
    const envs::PandaVector qdd =
        bank_.action(beta, kinematics, q, qd, scene).cwiseMax(-m.qdd_max).cwiseMin(m.qdd_max);
    qd = (qd + dt * qdd).cwiseMax(-m.qd_max).cwiseMin(m.qd_max);
    q = (q + dt * qd).cwiseMax(m.q_min).cwiseMin(m.q_max);
    for (envs::SphereObstacle& o : scene.obstacles) o.centre += dt * o.velocity;
    kinematics.evaluate(q, qd);
    const double gap = std::max(clearance(kinematics, scene), 0.0);
    cost += params_.goal_weight * (kinematics.tcp().position - scene.target).norm() +
            params_.collision_weight *
                std::exp(-gap * gap / (2.0 * params_.collision_length * params_.collision_length));
  }
  return cost / params_.horizon;
}

Eigen::MatrixXd PandaRolloutEvaluator::cost_matrix(const envs::PandaWorld& world) const {
  Eigen::MatrixXd C(kPandaExperts, 1);
  Eigen::VectorXd alone = Eigen::VectorXd::Zero(kPandaExperts);
  for (int i = 0; i < kPandaExperts; ++i) {
    alone.setZero();
    alone[i] = 1.0;
    C(i, 0) = rollout(world, alone);
  }
  return C;
}

double PandaRolloutEvaluator::blended_cost(const envs::PandaWorld& world, const Eigen::VectorXd& beta) const {
  return rollout(world, beta);
}

}  // namespace hipbot::blending
