#pragma once
// `auto`: a solver that picks a registered backend for each problem, by its class, size and reg,
// from the crossovers measured in BENCHMARKS.md ("Which unbalanced solver wins where" and "auto's
// crossover"), and says in its message which one it used. Opt-in: HiPBOT's default solver stays
// sinkhorn_unbalanced.
//
// The rule:
// - balanced exact (reg = 0): exact_lp;
// - balanced entropic: sinkhorn_balanced;
// - unbalanced: newton_cholmod for problems of at least 2 rows and 2 columns, at most
//   kNewtonMaxEntries entries and reg <= kNewtonMaxReg (small problems at small reg, where
//   Sinkhorn contracts slowly and Newton's per-step cost is small); sinkhorn_unbalanced otherwise.
// A backend that is not built in falls back to the Sinkhorn of the problem's class. Options go to
// the chosen backend as they are (its own keys included); time_limit_s counts from auto's start.

#include "solvers/solver.h"

namespace hipbot::solvers {

class SolverRegistry;

class AutoSolver final : public Solver {
 public:
  // The backends are looked up in `registry` at each solve; it must outlive the solver.
  explicit AutoSolver(const SolverRegistry& registry);

  static constexpr Eigen::Index kNewtonMaxEntries = 2500;
  static constexpr double kNewtonMaxReg = 0.01;

  // The backend the rule picks for `problem` (of class `problem_class`) among those available.
  std::string choose(const OtProblem& problem, ProblemClass problem_class) const;

 private:
  void do_solve(const OtProblem& problem, const SolverOptions& options, const SolveClock& clock,
                OtResult& result) const override;

  const SolverRegistry& registry_;
};

}  // namespace hipbot::solvers
