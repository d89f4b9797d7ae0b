// The main job's table: every available solver converges on the default cases and agrees.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "experiments/solver_comparison.h"
#include "solvers/solver_registry.h"

namespace hipbot::experiments {
namespace {

// Exact solvers converge and agree; the approximate one (cem_uot) has a plan on the blending
// sizes it takes, within its documented 1e-3 objective gap on the 8x1 blend.
TEST(SolverComparison, DefaultCasesConvergeAndAgree) {
  const auto rows = run_comparison(default_comparison_cases(7));
  ASSERT_GE(rows.size(), 6u);
  for (const ComparisonRow& row : rows) {
    SCOPED_TRACE(row.case_name + " / " + row.result.solver);
    const auto* solver = solvers::SolverRegistry::instance().find(row.result.solver);
    ASSERT_NE(solver, nullptr);
    if (solver->capabilities().approximate) {
      EXPECT_TRUE(row.result.evaluation.has_value()) << row.result.message;
      if (row.case_name.rfind("blend 8x1", 0) == 0) {
        EXPECT_LE(row.objective_gap, 1e-3);
      }
      continue;
    }
    const bool stalled_near_tol =
        row.result.status == solvers::Status::kStalled &&
        row.result.evaluation->optimality_residual.value_or(solvers::kInf) <=
            solver->capabilities().may_stall_within * solvers::SolverOptions{}.tol;
    EXPECT_TRUE(row.result.converged() || stalled_near_tol) << row.result.message;
    if (!std::isnan(row.plan_difference)) {
      EXPECT_LT(row.plan_difference, 1e-5);
      EXPECT_LT(row.objective_gap, 1e-7);
    }
  }
  std::ostringstream table;
  print_comparison(rows, table);
  EXPECT_NE(table.str().find("sinkhorn_unbalanced"), std::string::npos);
}

}  // namespace
}  // namespace hipbot::experiments
