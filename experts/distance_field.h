#pragma once
// The geometry experts need from a world: a signed distance with its gradient and curvature.
// Worlds (envs/) implement it for their shapes; experts depend only on this interface.

#include "experts/rmp.h"

namespace hipbot::experts {

struct DistanceSample {
  double distance = 0.0;   // signed: negative inside
  ConfigVector gradient;   // d distance / d p
  ConfigVector curvature;  // (d^2 distance / d p^2) v, for the velocity v asked about
};

class DistanceField {
 public:
  virtual ~DistanceField() = default;
  // Signed distance of point p, its gradient, and the Hessian applied to v.
  virtual DistanceSample sample(const ConfigVector& p, const ConfigVector& v) const = 0;
};

// A ball (a disc in 2-D) of the given radius: distance |p - c| - r.
class BallDistance final : public DistanceField {
 public:
  BallDistance(ConfigVector centre, double radius) : centre_(std::move(centre)), radius_(radius) {}
  DistanceSample sample(const ConfigVector& p, const ConfigVector& v) const override;

 private:
  ConfigVector centre_;
  double radius_;
};

}  // namespace hipbot::experts
