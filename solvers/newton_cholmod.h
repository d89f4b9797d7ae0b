#pragma once
// Newton's method on the entropic dual of entropic_dual.h, with a backtracking (Armijo) line
// search; each Newton system H d = -grad J, (n + m) x (n + m), is factorised by SuiteSparse
// CHOLMOD (cholmod_analyze + cholmod_factorize, supernodal or simplicial as CHOLMOD chooses).
//
// H = [diag(d_u)  P/s; P^T/s  diag(d_v)] is an arrowhead-like sparse matrix: its off-diagonal
// block is the plan. Option `truncation` drops plan entries below truncation * sqrt(H_ii H_jj)
// from the *Hessian only*, which makes it sparse when the plan is nearly a permutation (small
// reg). The objective, gradient, line search and stopping test always use every entry, so
// truncation changes the Newton direction (and the number of iterations), never the answer;
// the message reports the share of entries kept. Dropping off-diagonal entries keeps the
// unbalanced H diagonally dominant, hence positive definite; if CHOLMOD still finds it
// indefinite the step is refactorised without truncation.
//
// Unbalanced problems: after every step x moves along (u + t, v - t) to the best t, in closed
// form (EntropicDual::translate_optimally): along that direction J's curvature is ~reg / reg_m,
// and with reg_m >> reg the Newton steps overshoot there and the line search would shrink
// every step for it.
//
// Balanced problems: the dual is invariant to (u + t, v - t) and H is singular, so v_{m-1} is
// pinned at its initial value and the reduced system is solved.
//
// Small reg: far from the optimum the plain Newton step of a nearly singular H (rows whose plan
// entries underflow, a plan close to a permutation) can be so long that no halving of it lowers
// J, or H cannot be factorised. Then the step is recomputed from H + mu I with
// mu = lambda |grad J|_inf (Levenberg-Marquardt), lambda starting at 1 and growing 4-fold per
// failed attempt (up to 40); each full step accepted afterwards divides lambda by 4, so the shift
// fades as the gradient shrinks and the last steps are Newton's. Problems the plain step solves
// never use it. This takes Newton from 10 of 24 to 24 of 24 on the hard suite's reg 1e-3 problems
// (README "Hard problems"); the message counts the damped steps.
//
// Stopping: the stopping residual of entropic_dual.h <= SolverOptions::tol; max_iter counts
// Newton steps; time_limit_s is checked at each step. A line search that cannot decrease J
// (roundoff), or 5 steps in a row that neither halve the best residual nor lower J by more
// than its rounding (the residual's double-precision floor, reached when tol is below it), end
// with `stalled` and the residual reached.

#include "solvers/solver.h"

namespace hipbot::solvers {

class NewtonCholmodSolver final : public Solver {
 public:
  NewtonCholmodSolver();

 private:
  void do_solve(const OtProblem& problem, const SolverOptions& options, const SolveClock& clock,
                OtResult& result) const override;
};

}  // namespace hipbot::solvers
