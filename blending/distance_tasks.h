#pragma once
// 1-D distance task maps of robot points (envs' PointKinematics, DualArmPoint: a position, its
// Jacobian and Jdot qdot), for the manipulators' collision experts. Distances are divided by
// `unit` (RMPflow's gains are tuned for unit-sized tasks).

#include <Eigen/Core>
#include <algorithm>

#include "experts/rmp.h"

namespace hipbot::blending {

// x = distance / unit with J = n^T J_point / unit and the matching curvature term, for a robot
// point moving relative to a surface point moving at `surface_velocity`.
template <typename Point, typename Velocity>
experts::TaskState distance_state(double distance, const Eigen::Vector3d& normal, const Point& point,
                                  const Velocity& qd, const Eigen::Vector3d& surface_velocity,
                                  double curvature, double unit) {
  experts::TaskState task;
  task.x.resize(1);
  task.xdot.resize(1);
  task.Jdot_qdot.resize(1);
  task.x[0] = distance / unit;
  task.J = normal.transpose() * point.jacobian / unit;
  task.xdot[0] = normal.dot(point.jacobian * qd - surface_velocity) / unit;
  task.Jdot_qdot[0] = (normal.dot(point.jdot_qdot) + curvature) / unit;
  return task;
}

// The distance between the surfaces of two spheres on the robot (self-collision, one arm
// against the other, an arm against the torso).
// J = n^T (J_a - J_b); curvature (|v|^2 - (n.v)^2) / length, v the relative velocity.
template <typename PointA, typename PointB, typename Velocity>
experts::TaskState pair_state(const PointA& a, const PointB& b, double radii, const Velocity& qd, double unit) {
  const Eigen::Vector3d offset = a.position - b.position;
  const double length = std::max(offset.norm(), 1e-9);
  const Eigen::Vector3d n = offset / length;
  const Eigen::Vector3d relative = (a.jacobian - b.jacobian) * qd;
  const double along = n.dot(relative);
  experts::TaskState task;
  task.x.resize(1);
  task.xdot.resize(1);
  task.Jdot_qdot.resize(1);
  task.x[0] = (length - radii) / unit;
  task.J = n.transpose() * (a.jacobian - b.jacobian) / unit;
  task.xdot[0] = along / unit;
  task.Jdot_qdot[0] = (n.dot(a.jdot_qdot - b.jdot_qdot) + (relative.squaredNorm() - along * along) / length) / unit;
  return task;
}

}  // namespace hipbot::blending
