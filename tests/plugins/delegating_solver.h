#pragma once
// For the test plugins: a solver under a name of its own that hands every problem to the built-in
// sinkhorn_unbalanced, found by name in the registry the plugin shares with the tool.
#include <string>

#include "solvers/solver_registry.h"

namespace hipbot::test_plugins {

class DelegatingSolver final : public solvers::Solver {
 public:
  explicit DelegatingSolver(std::string name) : Solver(std::move(name), builtin().capabilities()) {}

 private:
  static const Solver& builtin() { return *solvers::SolverRegistry::instance().find("sinkhorn_unbalanced"); }
  void do_solve(const solvers::OtProblem& problem, const solvers::SolverOptions& options,
                const solvers::SolveClock&, solvers::OtResult& result) const override {
    result = builtin().solve(problem, options);
    result.solver = name();
  }
};

}  // namespace hipbot::test_plugins
