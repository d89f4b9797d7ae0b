#pragma once
// Forward kinematics of the Panda (panda_model.h) and, in one pass over the chain, the world
// positions of every collision sphere with its Jacobian and its Jdot qdot, plus the tool centre
// point's. Fixed-size Eigen types throughout; evaluate() allocates nothing.
//
// Modified DH: joint i turns about z_i of frame i (origin o_i). For a point p on link k,
//   J column j (j <= k) = z_j x (p - o_j),
//   Jdot qdot = sum_{j<=k} qd_j [ (w_j x z_j) x (p - o_j) + z_j x (pdot - odot_j) ],
// with w_j = sum_{l<=j} z_l qd_l the angular velocity of link j (z_j is fixed in frame j and
// invariant under its own rotation, so zdot_j = w_j x z_j).

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "envs/panda/model.h"

namespace hipbot::envs {

using PandaJacobian = Eigen::Matrix<double, 3, kPandaDof>;

struct PointKinematics {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  PandaJacobian jacobian = PandaJacobian::Zero();
  Eigen::Vector3d jdot_qdot = Eigen::Vector3d::Zero();
};

class PandaKinematics {
 public:
  // `base` places panda_link0 in the world.
  explicit PandaKinematics(PandaModel model, const Eigen::Isometry3d& base = Eigen::Isometry3d::Identity());

  // Frames of links 0..7, the hand (8) and the TCP (9) at q.
  void frames(const PandaVector& q, std::vector<Eigen::Isometry3d>& out) const;

  // Positions, Jacobians and Jdot qdot of every sphere (in model().spheres order) and of the TCP.
  void evaluate(const PandaVector& q, const PandaVector& qd);
  const std::vector<PointKinematics>& spheres() const { return spheres_; }
  const PointKinematics& tcp() const { return tcp_; }

  const PandaModel& model() const { return *model_; }

 private:
  PointKinematics point(const Eigen::Vector3d& p, int link, const PandaVector& qd) const;

  // Shared, so that copying the kinematics for a rollout copies no model data.
  std::shared_ptr<const PandaModel> model_;
  Eigen::Isometry3d base_;
  // Per evaluate(): frames of links 0..7 and the hand, joint axes and origins, their rates.
  std::array<Eigen::Isometry3d, 9> link_frames_;
  std::array<Eigen::Vector3d, kPandaDof> axes_, origins_, axis_rates_, origin_rates_;
  std::vector<PointKinematics> spheres_;
  PointKinematics tcp_;
};

}  // namespace hipbot::envs
