#include "experts/leaf_rmps.h"

#include <algorithm>
#include <cmath>

namespace hipbot::experts {
namespace {
TaskRmp scalar_rmp(double f, double M) {
  TaskRmp rmp;
  rmp.f = TaskVector::Constant(1, f);
  rmp.M = TaskMatrix::Constant(1, 1, M);
  return rmp;
}
}  // namespace

TaskRmp goal_attractor(const TaskVector& x, const TaskVector& xdot, const GoalAttractorParams& p) {
  const double r = x.norm();
  const double beta = std::exp(-r * r / (2.0 * p.sigma * p.sigma));
  const double w = (p.w_u - p.w_l) * beta + p.w_l;
  const TaskVector grad_w = -beta * (p.w_u - p.w_l) / (p.sigma * p.sigma) * x;
  TaskVector grad_phi = TaskVector::Zero(x.size());
  if (r > 1e-12) grad_phi = p.gain * w * std::tanh(p.alpha * r) / r * x;
  const TaskVector xi = -0.5 * (xdot.squaredNorm() * grad_w - 2.0 * xdot.dot(grad_w) * xdot);
  TaskRmp rmp;
  rmp.M = w * TaskMatrix::Identity(x.size(), x.size());
  rmp.f = -grad_phi - p.eta * w * xdot - xi;
  return rmp;
}

TaskRmp collision_avoidance(double x, double xdot, const CollisionAvoidanceParams& p) {
  double w = 1e10;
  double grad_w = 0.0;
  if (x > 0.0) {
    const double x2 = x * x;
    w = 1.0 / (x2 * x2);
    grad_w = -4.0 * w / x;
  }
  const double u = p.epsilon + std::min(0.0, xdot) * xdot;
  const double g = w * u;
  const double grad_u = 2.0 * std::min(0.0, xdot);
  const double grad_phi = p.alpha * w * grad_w;
  const double xi = 0.5 * xdot * xdot * u * grad_w;
  const double M = std::clamp(g + 0.5 * xdot * w * grad_u, -1e5, 1e5);
  const double f = std::clamp(-grad_phi - xi - p.eta * g * xdot, -1e10, 1e10);
  return scalar_rmp(f, M);
}

TaskRmp damper(const TaskVector& xdot, const DamperParams& p) {
  TaskRmp rmp;
  rmp.M = p.metric * TaskMatrix::Identity(xdot.size(), xdot.size());
  rmp.f = -p.metric * p.gain * xdot;
  return rmp;
}

TaskRmp curl(double distance_to_goal, double xdot, const CurlParams& p) {
  return scalar_rmp(p.gain * std::tanh(distance_to_goal / p.length) - p.damping * xdot, 1.0);
}

}  // namespace hipbot::experts
