// RMPflow's Theorem 2 (the HiPBOT paper's stability proposition) on the planar experts: with fixed
// temperatures beta > 0 and only geometric dynamical systems (goal attractor, collision avoidance,
// damper; the curl experts are not GDS), the energy
//   V = sum_i beta_i (Phi_i(x_i) + 1/2 xdot_i^T G_i xdot_i)
// does not increase along a trajectory (up to integration error) and the velocity vanishes.
#include <gtest/gtest.h>

#include <cmath>

#include "experts/distance_field.h"
#include "experts/leaf_rmps.h"
#include "experts/task_maps.h"

namespace hipbot::experts {
namespace {

// Phi(r) = gain int_0^r w(s) tanh(alpha s) ds: the attractor's force is radial, so it is the
// gradient of this potential. Simpson's rule, fine enough for 1e-10.
double goal_potential(double r, const GoalAttractorParams& p) {
  auto integrand = [&](double s) {
    const double w = (p.w_u - p.w_l) * std::exp(-s * s / (2 * p.sigma * p.sigma)) + p.w_l;
    return p.gain * w * std::tanh(p.alpha * s);
  };
  const int intervals = 2000;
  const double h = r / intervals;
  double sum = integrand(0.0) + integrand(r);
  for (int k = 1; k < intervals; ++k) sum += (k % 2 ? 4.0 : 2.0) * integrand(k * h);
  return sum * h / 3.0;
}

TEST(Stability, EnergyOfGdsExpertsDoesNotIncrease) {
  const GoalAttractorParams goal_params;
  const CollisionAvoidanceParams collision_params;
  const DamperParams damper_params;
  const ConfigVector goal = ConfigVector::Zero(2);
  const BallDistance ball((ConfigVector(2) << 1.6, 0.4).finished(), 0.5);
  const double beta_goal = 1.3, beta_collision = 0.7, beta_damper = 2.0;

  ConfigVector q = (ConfigVector(2) << 3.0, 0.2).finished();
  ConfigVector qdot = (ConfigVector(2) << -0.5, 1.0).finished();
  auto energy = [&](const ConfigVector& p, const ConfigVector& v) {
    const TaskState to_goal = translation_task(p, v, goal);
    const double r = to_goal.x.norm();
    const double w = (goal_params.w_u - goal_params.w_l) * std::exp(-r * r / 2.0) + goal_params.w_l;
    double V = beta_goal * (goal_potential(r, goal_params) + 0.5 * w * to_goal.xdot.squaredNorm());
    const TaskState to_ball = distance_task(p, v, ball, 0.0, 1.0);
    const double x = to_ball.x[0], xdot = to_ball.xdot[0];
    const double w_c = 1.0 / std::pow(x, 4);
    const double g = w_c * (collision_params.epsilon + std::min(0.0, xdot) * xdot);
    V += beta_collision * (0.5 * collision_params.alpha * w_c * w_c + 0.5 * g * xdot * xdot);
    V += beta_damper * 0.5 * damper_params.metric * v.squaredNorm();
    return V;
  };

  const double dt = 2e-4;
  double previous = energy(q, qdot);
  const double initial = previous;
  double worst_increase = 0.0, closest = 1e9;
  for (int step = 0; step < 150000; ++step) {  // 30 s
    ConfigRmp agent(2);
    const TaskState to_goal = translation_task(q, qdot, goal);
    add_pullback(to_goal, goal_attractor(to_goal.x, to_goal.xdot, goal_params), beta_goal, agent);
    const TaskState to_ball = distance_task(q, qdot, ball, 0.0, 1.0);
    add_pullback(to_ball, collision_avoidance(to_ball.x[0], to_ball.xdot[0], collision_params),
                 beta_collision, agent);
    add_pullback(translation_task(q, qdot, q), damper(qdot, damper_params), beta_damper, agent);
    const ConfigVector a = resolve(agent);
    qdot += a * dt;
    q += qdot * dt;
    closest = std::min(closest, to_ball.x[0]);
    if (step % 25 != 24) continue;  // the energy every 5 ms of simulated time
    const double V = energy(q, qdot);
    worst_increase = std::max(worst_increase, V - previous);
    previous = V;
  }
  EXPECT_LT(worst_increase, 1e-6 * initial) << "largest one-step energy increase";
  EXPECT_LT(previous, 0.01 * initial);
  EXPECT_LT(qdot.norm(), 1e-3);
  EXPECT_GT(closest, 0.0) << "the trajectory stays outside the obstacle";
  EXPECT_LT(closest, 0.5) << "and passes near it, so the collision expert matters";
}

}  // namespace
}  // namespace hipbot::experts
