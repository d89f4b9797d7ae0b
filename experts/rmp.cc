#include "experts/rmp.h"

#include <Eigen/SVD>

namespace hipbot::experts {

void add_pullback(const TaskState& task, const TaskRmp& rmp, double beta, ConfigRmp& into) {
  const TaskVector corrected = rmp.f - rmp.M * task.Jdot_qdot;
  into.f.noalias() += beta * (task.J.transpose() * corrected);
  into.M.noalias() += beta * (task.J.transpose() * rmp.M * task.J);
}

ConfigVector resolve(const ConfigRmp& rmp, double relative_cutoff, ResolveReport* report) {
  const Eigen::JacobiSVD<ConfigMatrix> svd(rmp.M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const auto& sigma = svd.singularValues();
  const double cutoff = relative_cutoff * (sigma.size() > 0 ? sigma[0] : 0.0);
  ConfigVector projected = svd.matrixU().transpose() * rmp.f;
  int clamped = 0;
  for (Eigen::Index k = 0; k < sigma.size(); ++k) {
    if (sigma[k] > cutoff && sigma[k] > 0.0) {
      projected[k] /= sigma[k];
    } else {
      projected[k] = 0.0;
      ++clamped;
    }
  }
  if (report != nullptr) report->clamped_singular_values = clamped;
  return svd.matrixV() * projected;
}

}  // namespace hipbot::experts
