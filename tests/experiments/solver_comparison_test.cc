// The main job's table: every available solver converges on the default cases and agrees.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "experiments/solver_comparison.h"

namespace hipbot::experiments {
namespace {

TEST(SolverComparison, DefaultCasesConvergeAndAgree) {
  const auto rows = run_comparison(default_comparison_cases(7));
  ASSERT_GE(rows.size(), 6u);
  for (const ComparisonRow& row : rows) {
    SCOPED_TRACE(row.case_name + " / " + row.result.solver);
    EXPECT_TRUE(row.result.converged()) << row.result.message;
    if (!std::isnan(row.plan_difference)) {
      EXPECT_LT(row.plan_difference, 1e-5);
    }
  }
  std::ostringstream table;
  print_comparison(rows, table);
  EXPECT_NE(table.str().find("sinkhorn_unbalanced"), std::string::npos);
}

}  // namespace
}  // namespace hipbot::experiments
