// exact_lp: optimality by its dual certificate, and the integer scaling of the masses.
#include <gtest/gtest.h>

#include "solvers/random_problems.h"
#include "solvers/solver_registry.h"

namespace hipbot::solvers {
namespace {

const Solver* exact_lp() { return SolverRegistry::instance().find("exact_lp"); }

void expect_dual_certificate(const OtProblem& p, const OtResult& r) {
  ASSERT_TRUE(r.converged()) << r.message;
  const Eigen::VectorXd& f = r.potentials.f;
  const Eigen::VectorXd& g = r.potentials.g;
  const double scale = std::max(1.0, p.C.cwiseAbs().maxCoeff());
  double dual_value = 0.0;
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    if (p.a[i] > 0) dual_value += p.a[i] * f[i];
  }
  for (Eigen::Index j = 0; j < p.cols(); ++j) {
    if (p.b[j] > 0) dual_value += p.b[j] * g[j];
  }
  const double cost = r.evaluation->transport_cost;
  EXPECT_NEAR(dual_value, cost, 1e-9 * scale * p.a.sum());  // strong duality: a.f + b.g = <P, C>
  for (Eigen::Index j = 0; j < p.cols(); ++j) {
    for (Eigen::Index i = 0; i < p.rows(); ++i) {
      if (p.a[i] == 0 || p.b[j] == 0) continue;
      EXPECT_LE(f[i] + g[j], p.C(i, j) + 1e-9 * scale);  // dual feasibility
    }
  }
  EXPECT_LE(r.evaluation->marginal_residual, 1e-12);
}

TEST(ExactLp, DualCertificateOnRandomProblems) {
  if (exact_lp() == nullptr) GTEST_SKIP() << "exact_lp not available";
  for (auto [n, m, seed] : {std::tuple{1, 1, 1}, {1, 9, 2}, {9, 1, 3}, {17, 23, 4}, {120, 80, 5}}) {
    SCOPED_TRACE(std::to_string(n) + "x" + std::to_string(m));
    const OtProblem p = random_points_problem(n, m, 0.0, kInf, seed, 3.0, 3.0);
    expect_dual_certificate(p, exact_lp()->solve(p));
  }
}

TEST(ExactLp, NegativeCostsZeroMassesAndIrrationalMasses) {
  if (exact_lp() == nullptr) GTEST_SKIP() << "exact_lp not available";
  OtProblem p = random_uniform_problem(15, 12, 0.0, kInf, 7);
  p.C.array() -= 0.5;
  p.C *= 1e3;
  p.a[3] = 0.0;
  p.b[0] = 0.0;
  p.a /= p.a.sum() / std::sqrt(2.0);  // mass sqrt(2): not representable in binary units
  p.b /= p.b.sum() / std::sqrt(2.0);
  const OtResult r = exact_lp()->solve(p);
  expect_dual_certificate(p, r);
  EXPECT_EQ(r.plan.row(3).maxCoeff(), 0.0);
  EXPECT_EQ(r.plan.col(0).maxCoeff(), 0.0);
}

TEST(ExactLp, TiesAcceptAnyOptimalVertex) {
  if (exact_lp() == nullptr) GTEST_SKIP() << "exact_lp not available";
  // Assignment with two optimal permutations: identity and swap on the first two rows.
  Eigen::MatrixXd C(3, 3);
  C << 1, 1, 5, 1, 1, 5, 5, 5, 0;
  const Eigen::VectorXd third = Eigen::VectorXd::Constant(3, 1.0 / 3);
  const OtProblem p = make_exact_problem(C, third, third);
  const OtResult r = exact_lp()->solve(p);
  expect_dual_certificate(p, r);
  EXPECT_NEAR(r.evaluation->transport_cost, 2.0 / 3.0, 1e-15);
}

TEST(ExactLp, TimeLimitIsCheckedBeforeTheStart) {
  if (exact_lp() == nullptr) GTEST_SKIP() << "exact_lp not available";
  EXPECT_FALSE(exact_lp()->capabilities().interruptible);
  // A limit that has passed by the time the backend starts (validation alone takes longer).
  SolverOptions options;
  options.time_limit_s = 1e-12;
  const OtResult r = exact_lp()->solve(random_points_problem(50, 50, 0.0, kInf, 1), options);
  EXPECT_EQ(r.status, Status::kTimeLimit) << r.message;
  EXPECT_EQ(r.plan.size(), 0);
}

}  // namespace
}  // namespace hipbot::solvers
