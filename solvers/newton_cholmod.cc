#include "solvers/newton_cholmod.h"

#include <cholmod.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "solvers/entropic_dual.h"
#include "solvers/number_text.h"

namespace hipbot::solvers {
namespace {

using Eigen::Index;

struct NewtonSettings {
  double truncation = 0.0;      // see newton_cholmod.h; 0 keeps every entry
  double armijo = 1e-4;         // sufficient-decrease constant of the line search
  int max_backtracks = 60;      // halvings of the step before the search gives up
  int initial_sweeps = 1;       // block-coordinate sweeps that make the starting point

  static std::vector<OptionSpec> specs() {
    return {{"truncation", "0",
             "drop Hessian entries P_ij < truncation * sqrt(H_ii H_jj) (direction only)"},
            {"armijo", "1e-4", "sufficient-decrease constant of the backtracking line search"},
            {"max_backtracks", "60", "step halvings before the line search gives up"},
            {"initial_sweeps", "1", "block-coordinate (Sinkhorn) sweeps that make the start, without warm start"}};
  }
  static NewtonSettings read(BackendOptionReader& reader) {
    NewtonSettings s;
    s.truncation = reader.number("truncation", s.truncation, -1e-300, 1.0);
    s.armijo = reader.number("armijo", s.armijo, 0.0, 0.5);
    s.max_backtracks = reader.integer("max_backtracks", s.max_backtracks, 1, 1000);
    s.initial_sweeps = reader.integer("initial_sweeps", s.initial_sweeps, 1, 1'000'000);
    return s;
  }
};

// One CHOLMOD workspace per solve (CHOLMOD is thread-safe across separate commons).
class CholmodSystem {
 public:
  CholmodSystem() {
    cholmod_start(&common_);
    common_.print = 0;
    common_.error_handler = nullptr;
  }
  ~CholmodSystem() {
    if (factor_ != nullptr) cholmod_free_factor(&factor_, &common_);
    if (matrix_ != nullptr) cholmod_free_sparse(&matrix_, &common_);
    cholmod_finish(&common_);
  }
  CholmodSystem(const CholmodSystem&) = delete;
  CholmodSystem& operator=(const CholmodSystem&) = delete;

  // The upper triangle of H over the unknowns (the first `unknowns` of the n + m variables):
  // u columns hold their diagonal, v_j columns the kept plan entries of column j, then their
  // diagonal. Returns the number of plan entries kept.
  Index assemble(const Eigen::MatrixXd& plan, const Eigen::VectorXd& diagonal, double scale,
                 Index unknowns, double truncation, double damping) {
    const Index n = plan.rows();
    const Index v_columns = unknowns - n;
    Index kept = 0;
    for (Index j = 0; j < v_columns; ++j) {
      for (Index i = 0; i < n; ++i) kept += keeps(plan(i, j), diagonal, scale, i, n + j, truncation);
    }
    const auto nonzeros = static_cast<size_t>(unknowns + kept);
    if (matrix_ == nullptr || matrix_->nzmax < nonzeros ||
        matrix_->ncol != static_cast<size_t>(unknowns)) {
      if (matrix_ != nullptr) cholmod_free_sparse(&matrix_, &common_);
      matrix_ = cholmod_allocate_sparse(unknowns, unknowns, nonzeros, /*sorted=*/1, /*packed=*/1,
                                        /*stype=*/1, CHOLMOD_REAL, &common_);
      pattern_changed_ = true;
    }
    if (matrix_ == nullptr) return -1;
    auto* column_start = static_cast<int*>(matrix_->p);
    auto* row = static_cast<int*>(matrix_->i);
    auto* value = static_cast<double*>(matrix_->x);
    int next = 0;
    for (Index k = 0; k < n; ++k) {
      column_start[k] = next;
      row[next] = static_cast<int>(k);
      value[next++] = diagonal[k] + damping;
    }
    for (Index j = 0; j < v_columns; ++j) {
      column_start[n + j] = next;
      for (Index i = 0; i < n; ++i) {
        if (!keeps(plan(i, j), diagonal, scale, i, n + j, truncation)) continue;
        if (row[next] != static_cast<int>(i)) pattern_changed_ = true;
        row[next] = static_cast<int>(i);
        value[next++] = plan(i, j) / scale;
      }
      row[next] = static_cast<int>(n + j);
      value[next++] = diagonal[n + j] + damping;
    }
    if (column_start[unknowns] != next) pattern_changed_ = true;
    column_start[unknowns] = next;
    return kept;
  }

  // Solves H d = rhs in place. False when CHOLMOD fails or finds H indefinite.
  bool solve(Eigen::VectorXd& rhs) {
    if (pattern_changed_ && factor_ != nullptr) cholmod_free_factor(&factor_, &common_);
    if (factor_ == nullptr) {
      factor_ = cholmod_analyze(matrix_, &common_);
      if (factor_ == nullptr) return false;
    }
    pattern_changed_ = false;
    if (!cholmod_factorize(matrix_, factor_, &common_) || common_.status != CHOLMOD_OK) {
      return false;
    }
    cholmod_dense b;
    b.nrow = static_cast<size_t>(rhs.size());
    b.ncol = 1;
    b.nzmax = b.nrow;
    b.d = b.nrow;
    b.x = rhs.data();
    b.z = nullptr;
    b.xtype = CHOLMOD_REAL;
    b.dtype = CHOLMOD_DOUBLE;
    cholmod_dense* solution = cholmod_solve(CHOLMOD_A, factor_, &b, &common_);
    if (solution == nullptr) return false;
    rhs = Eigen::Map<const Eigen::VectorXd>(static_cast<double*>(solution->x), rhs.size());
    cholmod_free_dense(&solution, &common_);
    return rhs.allFinite();
  }

 private:
  static bool keeps(double entry, const Eigen::VectorXd& diagonal, double scale, Index i, Index k,
                    double truncation) {
    return entry / scale >= truncation * std::sqrt(diagonal[i] * diagonal[k]);
  }

  cholmod_common common_{};
  cholmod_sparse* matrix_ = nullptr;
  cholmod_factor* factor_ = nullptr;
  bool pattern_changed_ = true;
};

}  // namespace

NewtonCholmodSolver::NewtonCholmodSolver()
    : Solver("newton_cholmod", [] {
        Capabilities caps;
        caps.summary = "Newton on the entropic dual, Hessian systems by SuiteSparse CHOLMOD";
        caps.problem_classes = {ProblemClass::kUnbalancedEntropic, ProblemClass::kBalancedEntropic};
        caps.max_entries = 4'000'000;  // a 2000 x 2000 dense Newton system
        caps.uses_warm_start = true;
        caps.options = NewtonSettings::specs();
        return caps;
      }()) {}

void NewtonCholmodSolver::do_solve(const OtProblem& problem, const SolverOptions& options,
                                   const SolveClock& clock, OtResult& result) const {
  BackendOptionReader reader(options, name());
  const NewtonSettings settings = NewtonSettings::read(reader);
  if (!accept_backend_options(reader, result)) return;

  EntropicDual dual(problem);
  DualProgress progress(dual, options, clock, result);
  const Index size = dual.size();
  const Index unknowns = dual.balanced() ? size - 1 : size;  // balanced: v_{m-1} pinned
  Eigen::VectorXd x(size), trial(size), gradient(size), trial_gradient(size), diagonal, step;
  dual.initial_point(x.data(), settings.initial_sweeps);
  dual.translate_optimally(x.data());
  double value = 0.0;
  if (!dual.evaluate(x.data(), &value, gradient.data())) {
    result.status = Status::kNumericalFailure;
    result.message = "the initial dual point overflows";
    return;
  }
  CholmodSystem system;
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
  // newton_cholmod.h); 0 until a plain step fails.
  double damping_factor = 0.0;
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
    if (clock.expired()) {
      stop(Status::kTimeLimit, "time_limit");
      break;
    }
    dual.hessian_diagonal(x.data(), diagonal);
    // J is recentred at x (value 0), so the line search compares changes computed to their own
    // precision, and changes below the rounding level count as no change: otherwise rows with
    // tiny plan entries, whose steps change J by less than its rounding, could never move.
    // Recentring after assembling keeps the Hessian the one of the cached plan.
    bool recentred = false;
    double noise = 0.0;  // J's rounding level at x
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
      const double damping =
          damping_factor * gradient.head(unknowns).lpNorm<Eigen::Infinity>();
      step = -gradient.head(unknowns);
      double truncation = settings.truncation;
      Index kept = system.assemble(dual.plan(), diagonal, dual.scale(), unknowns, truncation, damping);
      solved = kept >= 0 && system.solve(step);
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
    if (!solved && !recentred) {
      stop(Status::kNumericalFailure, "CHOLMOD could not factorise the Newton system");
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
    result.message += "; Hessians kept " +
                      number_text(100.0 * static_cast<double>(kept_entries) /
                                      static_cast<double>(total_entries), 3) +
                      "% of plan entries (truncation " + number_text(settings.truncation, 3) +
                      "; objective and residual use all)";
  }
  progress.finish(x.data());
}

}  // namespace hipbot::solvers
