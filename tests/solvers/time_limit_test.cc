// Every interruptible backend keeps time_limit_s: it returns within 1.2 x the limit + 50 ms,
// including phases it cannot interrupt (Ipopt's first iteration, a CHOLMOD factorisation), which
// it predicts from the size and does not start when they would not fit. Run serially (ctest
// RUN_SERIAL) so that the clock measures the solve; the sanitizer build, several times slower,
// checks the statuses only.
#include <gtest/gtest.h>

#include <chrono>

#include "solvers/random_problems.h"
#include "solvers/solver_registry.h"

namespace hipbot::solvers {
namespace {

class TimeLimit : public ::testing::TestWithParam<std::string> {};

TEST_P(TimeLimit, IsKeptOnTheLargestProblemTheBackendTakes) {
  const Solver* solver = SolverRegistry::instance().find(GetParam());
  if (solver == nullptr) GTEST_SKIP() << GetParam() << " is not available in this build";
  const Capabilities& caps = solver->capabilities();
  if (!caps.interruptible) GTEST_SKIP() << GetParam() << " cannot be interrupted (documented)";
  struct Case {
    Eigen::Index n;
    double limit_s;
  };
  // The cases: ipopt_uot at 500 x 500 with 0.1 s, newton_cholmod at 2000 x 2000 with 0.5 s.
  for (const Case c : {Case{2000, 0.5}, Case{500, 0.1}, Case{60, 0.05}}) {
    const bool balanced = !caps.accepts(ProblemClass::kUnbalancedEntropic);
    if (!caps.accepts(balanced ? ProblemClass::kBalancedEntropic : ProblemClass::kUnbalancedEntropic) ||
        !caps.takes_size(c.n, c.n)) {
      continue;
    }
    const OtProblem problem = random_points_problem(c.n, c.n, 0.01, balanced ? kInf : 1.0, 1);
    SolverOptions options;
    options.time_limit_s = c.limit_s;
    options.max_iter = 1'000'000;
    options.tol = 1e-14;  // out of reach: the limit, not convergence, ends the solve
    const auto start = std::chrono::steady_clock::now();
    const OtResult result = solver->solve(problem, options);
    const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    SCOPED_TRACE(std::to_string(c.n) + "x" + std::to_string(c.n) + ", limit " + std::to_string(c.limit_s) +
                 " s: " + std::string(to_string(result.status)) + " in " + std::to_string(elapsed_s) +
                 " s: " + result.message);
    EXPECT_TRUE(result.status == Status::kTimeLimit || result.status == Status::kStalled ||
                result.converged());
    EXPECT_GT(result.plan.size(), 0) << "a stop on time returns the last iterate";
#ifndef HIPBOT_SANITIZER_BUILD
    EXPECT_LE(elapsed_s, 1.2 * c.limit_s + 0.05);
#endif
    std::printf("%s %ldx%ld, limit %.2f s: %s in %.3f s\n", GetParam().c_str(), static_cast<long>(c.n),
                static_cast<long>(c.n), c.limit_s, std::string(to_string(result.status)).c_str(), elapsed_s);
    break;  // the largest size the backend takes
  }
}

// cem_uot's first round with a large population: its samples' storage used to be allocated
// whole before the clock was looked at (1e5 plans of 31 x 32, 1.6 GB: 9 s against a 0.2 s limit).
TEST(TimeLimitCem, ALargePopulationIsStoppedOnTime) {
  const OtProblem problem = random_uniform_problem(31, 32, 0.05, 1.0, 1);
  SolverOptions options;
  options.time_limit_s = 0.2;
  options.backend = {{"population", 100000}, {"elites", 10}};
  const auto start = std::chrono::steady_clock::now();
  const OtResult result = SolverRegistry::instance().solve("cem_uot", problem, options);
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(result.status, Status::kTimeLimit) << result.message;
  EXPECT_GT(result.plan.size(), 0) << "the best sample so far is returned";
#ifndef HIPBOT_SANITIZER_BUILD
  EXPECT_LE(elapsed_s, 1.2 * options.time_limit_s + 0.05) << result.message;
#endif
}

// newton_cholmod's set-up and final plan (-C/reg, the starting sweep, two evaluations: ~0.3 s at
// 2000 x 2000) used to run outside its budget: 0.37 s in the solver, 0.57 s in all, at 0.2 s. They
// are predicted from the size now, and not started when they would not fit.
TEST(TimeLimitNewton, TheSetUpAndTheFinalPlanAreBudgeted) {
  const Solver* solver = SolverRegistry::instance().find("newton_cholmod");
  if (solver == nullptr) GTEST_SKIP() << "newton_cholmod is not available in this build";
  const OtProblem problem = random_points_problem(2000, 2000, 0.01, 1.0, 1);
  for (const double limit_s : {0.2, 1.0}) {  // refused up front; set up, then the first step refused
    SolverOptions options;
    options.time_limit_s = limit_s;
    options.tol = 1e-14;
    const auto start = std::chrono::steady_clock::now();
    const OtResult result = solver->solve(problem, options);
    const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    SCOPED_TRACE("limit " + std::to_string(limit_s) + " s: " + std::to_string(elapsed_s) +
                 " s: " + result.message);
    EXPECT_EQ(result.status, Status::kTimeLimit);
    ASSERT_GT(result.plan.size(), 0);
    EXPECT_TRUE(result.plan.allFinite());
#ifndef HIPBOT_SANITIZER_BUILD
    EXPECT_LE(elapsed_s, 1.2 * limit_s + 0.05);
#endif
  }
}

INSTANTIATE_TEST_SUITE_P(AllRegistered, TimeLimit, ::testing::ValuesIn(SolverRegistry::instance().names()),
                         [](const ::testing::TestParamInfo<std::string>& param) { return param.param; });

}  // namespace
}  // namespace hipbot::solvers
