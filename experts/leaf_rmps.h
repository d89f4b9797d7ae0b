#pragma once
// Leaf RMPs in their task spaces, with the formulas and default parameters of RMPflow (Cheng et
// al. 2018, its reference implementation's GoalAttractorUni, CollisionAvoidance and damping
// leaves), and the HiPBOT paper's curl expert. Parameters are in the task space's units.

#include "experts/rmp.h"

namespace hipbot::experts {

// Goal attractor on x = q - goal:
//   w(x) = (w_u - w_l) exp(-|x|^2 / 2 sigma^2) + w_l,   M = w I,
//   f = -gain w s(|x|) x/|x| - eta w xdot - xi,   s(r) = tanh(alpha r) (soft normalisation),
//   xi = -1/2 (|xdot|^2 grad w - 2 (xdot . grad w) xdot)   (the metric's curvature term).
struct GoalAttractorParams {
  double w_u = 10.0;
  double w_l = 1.0;
  double sigma = 1.0;
  double alpha = 1.0;
  double gain = 4.0;
  double eta = 2.0;
};
TaskRmp goal_attractor(const TaskVector& x, const TaskVector& xdot, const GoalAttractorParams& p);

// Collision avoidance on the 1-D distance x (> 0 outside):
//   w = 1 / x^4,  u = epsilon + min(0, xdot) xdot,  g = w u,
//   M = g + 1/2 xdot w du/dxdot,   f = -alpha w dw/dx - 1/2 xdot^2 u dw/dx - eta g xdot,
// with M and f clipped to [-1e5, 1e5] and [-1e10, 1e10]; inside (x <= 0) w is 1e10.
struct CollisionAvoidanceParams {
  double epsilon = 0.2;
  double alpha = 1e-5;
  double eta = 0.0;
};
TaskRmp collision_avoidance(double x, double xdot, const CollisionAvoidanceParams& p);

// Damping on the configuration (identity task): M = metric I, f = -metric gain xdot.
struct DamperParams {
  double metric = 0.1;
  double gain = 1.0;
};
TaskRmp damper(const TaskVector& xdot, const DamperParams& p);

// Curl expert on a 1-D direction task (direction_task with n normal to the goal direction):
//   f = gain tanh(distance_to_goal / length) - damping xdot,  M = 1.
// Two of them, with n and -n, turn each way; the blend decides which acts.
struct CurlParams {
  double gain = 25.0;
  double damping = 2.0;
  double length = 1.0;
};
TaskRmp curl(double distance_to_goal, double xdot, const CurlParams& p);

}  // namespace hipbot::experts
