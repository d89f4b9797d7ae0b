#include "solvers/dual_newton.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "solvers/entropic_dual.h"
#include "solvers/number_text.h"

namespace hipbot::solvers {

using Eigen::Index;

namespace {

// Before the first Newton step and after the last, the iteration does O(n m) work it cannot
// interrupt: -C/reg and the plan's storage (first touched), the starting sweeps, the evaluation
// at the start and the one that forms the returned plan. Per plan entry, measured with
// EntropicDual at 500^2-2000^2 on a loaded 2-core AMD EPYC: construction 20-40 ns, a sweep 5 ns,
// an evaluation 25-34 ns; the rates below are the upper ends.
constexpr double kSetUpSecondsPerEntry = 4e-8;
constexpr double kSweepSecondsPerEntry = 6e-9;
constexpr double kEvaluationSecondsPerEntry = 3.5e-8;

double predicted_fixed_work_s(const OtProblem& problem, int sweeps) {
  const bool warm = problem.warm_start.has_value();
  return static_cast<double>(problem.C.size()) *
         (kSetUpSecondsPerEntry + (warm ? 0 : sweeps) * kSweepSecondsPerEntry +
          2.0 * kEvaluationSecondsPerEntry);
}

}  // namespace

const core::Schema<NewtonSettings>& newton_options_schema(NewtonBackend backend) {
  using S = NewtonSettings;
  auto make = [](bool with_truncation, bool with_initial_sweeps) {
    core::Schema<S> s;
    if (with_truncation) {
      s.number(
          "truncation", [](S& x) -> double& { return x.truncation; }, core::closed(0.0, 1.0),
          "drop Hessian entries P_ij < truncation * sqrt(H_ii H_jj) (direction only); 0 keeps all");
    }
    s.number(
        "armijo", [](S& x) -> double& { return x.armijo; }, core::positive(0.5),
        "sufficient-decrease constant of the backtracking line search");
    s.integer<int>(
        "max_backtracks", [](S& x) -> int& { return x.max_backtracks; }, 1, 1000,
        "step halvings before the line search gives up");
    if (with_initial_sweeps) {
      s.integer<int>(
          "initial_sweeps", [](S& x) -> int& { return x.initial_sweeps; }, 1, 1'000'000,
          "block-coordinate (Sinkhorn) sweeps that make the start, without warm start");
    }
    return s;
  };
  static const core::Schema<S> dense = make(false, true), cholmod = make(true, true),
                               small = make(false, false);
  switch (backend) {
    case NewtonBackend::kDense:
      return dense;
    case NewtonBackend::kCholmod:
      return cholmod;
    case NewtonBackend::kSmall:
      break;
  }
  return small;
}

void solve_by_dual_newton(const OtProblem& problem, const SolverOptions& options, const SolveClock& clock,
                          NewtonBackend backend, NewtonSystem& system, OtResult& result) {
  const NewtonSettings settings = backend_settings(newton_options_schema(backend), options);
  if (std::isfinite(options.time_limit_s)) {
    if (const double fixed_s = predicted_fixed_work_s(problem, settings.initial_sweeps);
        fixed_s > clock.remaining_s()) {
      result.status = Status::kTimeLimit;
      result.message = "time_limit: setting up the dual and forming its plan would take about " +
                       number_text(fixed_s, 2) + " s (predicted from the size; it cannot be interrupted), " +
                       "more than the " + number_text(std::max(0.0, clock.remaining_s()), 2) +
                       " s left; the plan is the product of the marginals";
      // Column by column into the result's storage: one allocation (the product expression made
      // two temporaries of n x m, whose page faults cost more than the refusal saves).
      const double scale = std::sqrt(problem.a.sum() * problem.b.sum());
      result.plan.resize(problem.rows(), problem.cols());
      for (Index j = 0; j < problem.cols(); ++j) result.plan.col(j) = problem.a * (problem.b[j] / scale);
      return;
    }
  }
  EntropicDual dual(problem);
  DualProgress progress(dual, options, clock, result);
  const Index size = dual.size();
  const Index unknowns = dual.balanced() ? size - 1 : size;  // balanced: v_{m-1} pinned
  Eigen::VectorXd x(size), trial(size), gradient(size), trial_gradient(size), diagonal, step;
  dual.initial_point(x.data(), settings.initial_sweeps);
  dual.translate_optimally(x.data());
  double value = 0.0;
  const double evaluation_start_s = clock.elapsed_s();
  if (!dual.evaluate(x.data(), &value, gradient.data())) {
    result.status = Status::kNumericalFailure;
    result.message = "the initial dual point overflows";
    return;
  }
  // What one more evaluation costs: each step makes at least two (the line-search trial and the
  // point after the translation), and finish() one to form the plan.
  const double evaluation_s = clock.elapsed_s() - evaluation_start_s;
  Index kept_entries = 0, total_entries = 0;
  int iteration = 0;
  // Steps that neither halved the best residual nor lowered J beyond its rounding: near the
  // double-precision floor of the residual (about (reg_m / reg) * eps per unit of
  // log-marginal, see README) steps are noise.
  constexpr int kStepsWithoutProgress = 5;
  constexpr int kMaxDampingRaises = 40;
  constexpr double kDampingGrowth = 4.0;
  int steps_without_progress = 0;
  double best_residual = kInf;
  bool made_progress = true;  // the last step lowered J by more than its rounding level
  // The Levenberg-Marquardt shift of H's diagonal is damping_factor * |gradient|_inf (see
  // dual_newton.h); 0 until a plain step fails.
  double damping_factor = 0.0;
  double last_step_s = -1.0;  // the last assemble + solve; < 0 before the first
  int damped_steps = 0;
  auto stop = [&](Status status, const std::string& why) {
    result.status = status;
    result.message = why + ", residual " + number_text(progress.last_residual(), 3) + " after " +
                     std::to_string(iteration) + " Newton steps";
  };
  for (;; ++iteration) {
    if (progress.stopping_test_holds(x.data(), iteration)) {
      stop(Status::kConverged, "converged");
      break;
    }
    if (progress.last_residual() < 0.5 * best_residual || made_progress) {
      best_residual = std::min(best_residual, progress.last_residual());
      steps_without_progress = 0;
    } else if (++steps_without_progress >= kStepsWithoutProgress) {
      stop(Status::kStalled, "the residual stopped decreasing (double-precision floor)");
      break;
    }
    if (iteration >= options.max_iter) {
      stop(Status::kIterationLimit, "iteration_limit");
      break;
    }
    if (clock.expired() || clock.remaining_s() < evaluation_s) {
      stop(Status::kTimeLimit, "time_limit");
      break;
    }
    dual.hessian_diagonal(x.data(), diagonal);
    // J is recentred at x (value 0), so the line search compares changes computed to their own
    // precision, and changes below the rounding level count as no change: otherwise rows with
    // tiny plan entries, whose steps change J by less than its rounding, could never move.
    // Recentring after assembling keeps the Hessian the one of the cached plan.
    bool recentred = false;
    std::string out_of_time;  // set when the next factorisation would not fit the time left
    double noise = 0.0;       // J's rounding level at x
    double trial_value = 0.0;
    bool accepted = false, solved = false;
    double step_length = 0.0;
    for (int raise = 0;; ++raise) {
      if (raise > 0) {
        // Restore the cache at x (the line search overwrote it): recentred, x evaluates to the
        // reference plan exactly.
        dual.evaluate(x.data(), &value, trial_gradient.data());
        damping_factor = damping_factor > 0.0 ? kDampingGrowth * damping_factor : 1.0;
      }
      const double damping = damping_factor * gradient.head(unknowns).lpNorm<Eigen::Infinity>();
      step = -gradient.head(unknowns);
      double truncation = settings.truncation;
      if (std::isfinite(options.time_limit_s)) {
        const double predicted_s =
            (last_step_s >= 0.0
                 ? last_step_s
                 : system.predicted_first_step_s(unknowns, dual.rows() * (unknowns - dual.rows()))) +
            3.0 * evaluation_s;
        if (predicted_s > clock.remaining_s()) {
          out_of_time = "time_limit: the next Newton step would take about " + number_text(predicted_s, 2) +
                        " s (" + system.factorisation_name() + ", " +
                        (last_step_s >= 0.0 ? "as long as the last" : "predicted from its size") +
                        ", and three evaluations of the dual" + "), more than the " +
                        number_text(std::max(0.0, clock.remaining_s()), 2) + " s left";
          break;
        }
      }
      const double step_start_s = clock.elapsed_s();
      Index kept = system.assemble(dual.plan(), diagonal, dual.scale(), unknowns, truncation, damping);
      solved = kept >= 0 && system.solve(step);
      last_step_s = clock.elapsed_s() - step_start_s;
      if (!solved && truncation > 0.0) {
        truncation = 0.0;
        step = -gradient.head(unknowns);
        kept = system.assemble(dual.plan(), diagonal, dual.scale(), unknowns, truncation, damping);
        solved = kept >= 0 && system.solve(step);
      }
      if (solved) {
        kept_entries += kept;
        total_entries += dual.rows() * (unknowns - dual.rows());
        if (!recentred && !dual.recentre(x.data())) {
          stop(Status::kNumericalFailure, "the dual point overflows");
          return;
        }
        if (!recentred) noise = dual.rounding_level();
        recentred = true;
        value = 0.0;
        const double slope = gradient.head(unknowns).dot(step);
        double t = 1.0;
        for (int backtrack = 0; backtrack < settings.max_backtracks; ++backtrack, t *= 0.5) {
          trial = x;
          trial.head(unknowns) += t * step;
          if (dual.evaluate(trial.data(), &trial_value, trial_gradient.data()) &&
              trial_value <= value + settings.armijo * t * slope + noise + dual.rounding_level()) {
            accepted = true;
            step_length = t;
            break;
          }
        }
      }
      if (accepted || raise >= kMaxDampingRaises) break;
    }
    if (!out_of_time.empty()) {
      result.status = Status::kTimeLimit;
      result.message = out_of_time + "; residual " + number_text(progress.last_residual(), 3) + " after " +
                       std::to_string(iteration) + " Newton steps";
      break;
    }
    if (!solved && !recentred) {
      stop(Status::kNumericalFailure,
           std::string(system.factorisation_name()) + " could not factorise the Newton system");
      return;
    }
    if (!accepted) {
      // Leave the dual's cache at x for finish().
      dual.evaluate(x.data(), &value, gradient.data());
      stop(Status::kStalled, "the line search made no progress (roundoff)");
      break;
    }
    if (damping_factor > 0.0) {
      if (step_length == 1.0) damping_factor /= kDampingGrowth;
      ++damped_steps;
    }
    made_progress = trial_value < -(noise + dual.rounding_level());
    x.swap(trial);
    gradient.swap(trial_gradient);
    value = trial_value;
    if (!dual.balanced()) {
      dual.translate_optimally(x.data());
      if (!dual.evaluate(x.data(), &value, gradient.data())) {
        stop(Status::kNumericalFailure, "the translated dual point overflows");
        return;
      }
    }
  }
  result.iterations = iteration;
  if (damped_steps > 0) {
    result.message += "; " + std::to_string(damped_steps) + " damped (Levenberg-Marquardt) steps";
  }
  if (total_entries > 0 && settings.truncation > 0.0) {
    result.message +=
        "; Hessians kept " +
        number_text(100.0 * static_cast<double>(kept_entries) / static_cast<double>(total_entries), 3) +
        "% of plan entries (truncation " + number_text(settings.truncation, 3) +
        "; objective and residual use all)";
  }
  progress.finish(x.data());
}

}  // namespace hipbot::solvers
