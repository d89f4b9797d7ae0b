#include "experts/distance_field.h"

namespace hipbot::experts {

DistanceSample BallDistance::sample(const ConfigVector& p, const ConfigVector& v) const {
  const ConfigVector offset = p - centre_;
  const double norm = offset.norm();
  DistanceSample s;
  s.distance = norm - radius_;
  if (norm == 0.0) {  // at the centre every direction is steepest: pick none
    s.gradient = ConfigVector::Zero(p.size());
    s.curvature = ConfigVector::Zero(p.size());
    return s;
  }
  s.gradient = offset / norm;
  // Hessian (I - u u^T) / |p - c| applied to v.
  s.curvature = (v - s.gradient * s.gradient.dot(v)) / norm;
  return s;
}

}  // namespace hipbot::experts
