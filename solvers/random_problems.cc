#include "solvers/random_problems.h"

#include <random>

namespace hipbot::solvers {
namespace {

Eigen::VectorXd random_masses(Eigen::Index size, double mass, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> uniform(0.1, 1.0);
  Eigen::VectorXd w(size);
  for (Eigen::Index k = 0; k < size; ++k) w[k] = uniform(rng);
  return w * (mass / w.sum());
}

}  // namespace

OtProblem random_uniform_problem(Eigen::Index n, Eigen::Index m, double reg, double reg_m,
                                 std::uint64_t seed, double mass_a, double mass_b) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  Eigen::MatrixXd C(n, m);
  for (Eigen::Index j = 0; j < m; ++j) {
    for (Eigen::Index i = 0; i < n; ++i) C(i, j) = uniform(rng);
  }
  Eigen::VectorXd a = random_masses(n, mass_a, rng);
  Eigen::VectorXd b = random_masses(m, mass_b, rng);
  return make_unbalanced_problem(std::move(C), std::move(a), std::move(b), reg, reg_m);
}

OtProblem random_points_problem(Eigen::Index n, Eigen::Index m, double reg, double reg_m,
                                std::uint64_t seed, double mass_a, double mass_b) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  Eigen::MatrixX2d x(n, 2), y(m, 2);
  for (Eigen::Index i = 0; i < n; ++i) x.row(i) << uniform(rng), uniform(rng);
  for (Eigen::Index j = 0; j < m; ++j) y.row(j) << uniform(rng), uniform(rng);
  Eigen::MatrixXd C(n, m);
  for (Eigen::Index j = 0; j < m; ++j) {
    C.col(j) = (x.rowwise() - y.row(j)).rowwise().squaredNorm();
  }
  if (C.maxCoeff() > 0.0) C /= C.maxCoeff();
  Eigen::VectorXd a = random_masses(n, mass_a, rng);
  Eigen::VectorXd b = random_masses(m, mass_b, rng);
  return make_unbalanced_problem(std::move(C), std::move(a), std::move(b), reg, reg_m);
}

}  // namespace hipbot::solvers
