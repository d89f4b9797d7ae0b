#include "solvers/sinkhorn.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <sstream>
#include <utility>

#include "solvers/number_text.h"
#include "solvers/objective.h"
#include "solvers/safe_exp.h"
#include "solvers/thread_pool.h"

namespace hipbot::solvers {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

// out_k = LSE_l((p_l - M_lk) / eps) for every column k of M; buf has M.rows() entries.
void column_lse(const MatrixXd& M, const VectorXd& p, double inv_eps, VectorXd& out, VectorXd& buf) {
  if (M.rows() == 1) {  // the log-sum-exp of one term is the term
    out.array() = (p[0] - M.row(0).transpose().array()) * inv_eps;
    return;
  }
  for (Index k = 0; k < M.cols(); ++k) {
    buf.array() = (p.array() - M.col(k).array()) * inv_eps;
    const double largest = buf.maxCoeff();
    out[k] = largest + std::log((buf.array() - largest).exp().sum());
  }
}

// out_i = LSE_k((p_k - M_ik) / eps) over the rows of a column-major M, without transposing it:
// one pass for the row maxima, one for the sums. buf has M.rows() entries.
void row_lse(const MatrixXd& M, const VectorXd& p, double inv_eps, VectorXd& out, VectorXd& buf) {
  out.setConstant(-kInf);
  for (Index k = 0; k < M.cols(); ++k) out.array() = out.array().max(p[k] - M.col(k).array());
  buf.setZero();
  for (Index k = 0; k < M.cols(); ++k) {
    buf.array() += ((p[k] - M.col(k).array() - out.array()) * inv_eps).exp();
  }
  out.array() = out.array() * inv_eps + buf.array().log();
}

double log_sum_exp(const VectorXd& x) {
  const double largest = x.maxCoeff();
  return largest + std::log((x.array() - largest).exp().sum());
}

std::string short_number(double value) { return number_text(value, 3); }

// Problems at least this large use the kernel-domain path under domain "auto": below it the
// log-sum-exp sweeps are as fast and K would be rebuilt for few sweeps.
constexpr Eigen::Index kKernelMinEntries = 4096;
// Largest |f - fa| / eps (log of a scaling) before K is rebuilt; e^30 ~ 1e13 keeps every
// matrix-vector product far from overflow.
constexpr double kAbsorbLog = 30.0;
// The kernel-domain work is cut into fixed blocks (columns of K, for K v, K^T u and the builds of K
// and of the plan), whatever the number of threads: each block's arithmetic is the
// same whichever thread runs it, so results do not depend on "threads".
constexpr Eigen::Index kColBlock = 256;
int block_count(Eigen::Index size, Eigen::Index block) {
  return static_cast<int>((size + block - 1) / block);
}

// One solve: workspace allocated once, sweeps allocate nothing.
class LogDomainScaling {
 public:
  // `translate`: the translation step (unbalanced); `epsilon_scaling` empty: automatic.
  LogDomainScaling(const OtProblem& problem, const SinkhornSettings& settings, bool translate,
                   std::optional<bool> epsilon_scaling, const SolverOptions& options, const SolveClock& clock,
                   OtResult& result)
      : problem_(problem),
        settings_(settings),
        translate_(translate),
        epsilon_scaling_(epsilon_scaling),
        options_(options),
        clock_(clock),
        result_(result),
        unbalanced_(!problem.balanced()),
        use_kernel_(settings.domain == SweepDomain::kKernel ||
                    (settings.domain == SweepDomain::kAuto && problem.C.size() >= kKernelMinEntries)),
        C_(problem.C),
        log_a_(problem.a.array().log()),
        log_b_(problem.b.array().log()),
        s_(problem.rows()),
        t_(problem.cols()),
        buf_n_(problem.rows()),
        buf_m_(problem.cols()) {
    if (use_kernel_ && settings.threads > 1) pool_.emplace(settings.threads);
    if (problem.warm_start) {
      f_ = problem.warm_start->f;
      g_ = problem.warm_start->g;
    } else {
      f_ = VectorXd::Zero(problem.rows());
      g_ = VectorXd::Zero(problem.cols());
    }
    if (use_kernel_) {
      K_.resize(problem.rows(), problem.cols());
      partial_sums_.resize(problem.rows(), block_count(problem.cols(), kColBlock));
    } else {
      Ct_ = problem.C.transpose();
    }
    if (options.trace) result.trace.reserve(std::min(options.max_iter, 100000));
  }

 private:
  // Entries of column j of the plan at the current potentials.
  auto plan_column(Index j, double inv_eps) const {
    return exp_or_zero((f_.array() + g_[j] - C_.col(j).array()) * inv_eps);
  }

 public:
  void run() {
    const double reg = problem_.reg;
    bool finished = false;
    const bool automatic = !epsilon_scaling_.has_value();
    const double spread = automatic || *epsilon_scaling_ ? C_.maxCoeff() - C_.minCoeff() : 0.0;
    const bool epsilon_scaling = automatic ? spread / reg > kAutoEpsilonScalingRange : *epsilon_scaling_;
    if (epsilon_scaling) {
      double eps = settings_.epsilon_start > 0.0 ? settings_.epsilon_start : spread;
      for (; eps > reg && !finished; eps *= settings_.epsilon_decay) {
        finished = !run_stage(eps, settings_.epsilon_stage_tol, /*final_stage=*/false);
      }
    }
    if (!finished && run_stage(reg, options_.tol, /*final_stage=*/true)) {
      result_.status = Status::kIterationLimit;
      result_.message = iteration_limit_message();
    }
    result_.iterations = iterations_;
    result_.message += domain_note();
    if (epsilon_scaling && automatic) {
      result_.message +=
          "; epsilon scaling on by itself ((max C - min C) / reg = " + short_number(spread / reg) +
          " > 708: the kernel underflows)";
    }
    if (result_.status == Status::kNumericalFailure) return;
    result_.potentials = Potentials{f_, g_};
    // The plan takes over the n x m workspace (K or C^T): one large allocation less per solve,
    // which for big problems saves thousands of page faults.
    if (use_kernel_) {
      form_plan_from_kernel(1.0 / reg);
      result_.plan = std::move(K_);
      return;
    }
    Ct_.resize(problem_.rows(), problem_.cols());  // same size: the buffer is kept
    const double inv_eps = 1.0 / reg;
    for (Index j = 0; j < C_.cols(); ++j) {
      Ct_.col(j).array() = plan_column(j, inv_eps);
    }
    result_.plan = std::move(Ct_);
  }

 private:
  // Sweeps at regularisation eps until the residual is <= tol. Returns true when the stage ran
  // out of sweeps (the caller decides what that means), false when the solve is finished
  // (converged on the final stage, or stopped by time or a numerical failure).
  bool run_stage(double eps, double tol, bool final_stage) {
    const double inv_eps = 1.0 / eps;
    const double rho_a = problem_.reg_m_a;
    const double rho_b = problem_.reg_m_b;
    const double k_a = unbalanced_ ? rho_a / (rho_a + eps) : 1.0;
    const double k_b = unbalanced_ ? rho_b / (rho_b + eps) : 1.0;
    const double translation_scale = rho_a * rho_b / (rho_a + rho_b);
    const bool translate = unbalanced_ && translate_;
    if (!final_stage && iterations_ >= options_.max_iter) return true;  // no sweep left for it
    // The stall diagnosis is about this stage's residual: an earlier stage had another eps.
    best_residual_ = kInf;
    best_residual_iteration_ = iterations_;
    bool t_current = false;  // t_ holds the column log-sums of the current (f, g) at this eps
    if (kernel_eps_inv_ != inv_eps) kernel_ready_ = false;  // K was built for another stage
    // K from the starting potentials, so that the first sweep is matrix-vector products too.
    if (use_kernel_) maintain_kernel(inv_eps);

    while (iterations_ < options_.max_iter) {
      row_log_sums(inv_eps);  // s_i = LSE_j((g_j - C_ij) / eps)
      if (t_current) {
        const Verdict verdict = judge(eps, inv_eps, tol, final_stage);
        if (verdict != Verdict::kContinue) return verdict == Verdict::kStageDone;
      }
      if (clock_.expired()) {
        result_.status = Status::kTimeLimit;
        result_.message = "time_limit: stopped after " + std::to_string(iterations_) + " sweeps, residual " +
                          short_number(last_residual_);
        return false;
      }
      f_.array() = (k_a * eps) * (log_a_ - s_.array());
      column_log_sums(inv_eps);  // t_j = LSE_i((f_i - C_ij) / eps)
      g_.array() = (k_b * eps) * (log_b_ - t_.array());
      if (translate) {
        buf_n_.array() = log_a_ - f_.array() / rho_a;
        buf_m_.array() = log_b_ - g_.array() / rho_b;
        const double shift = translation_scale * (log_sum_exp(buf_n_) - log_sum_exp(buf_m_));
        f_.array() += shift;
        g_.array() -= shift;
        t_.array() += shift * inv_eps;
      }
      t_current = true;
      ++iterations_;
      if (use_kernel_) maintain_kernel(inv_eps);
    }
    // Out of sweeps: judge the potentials that are returned (the loop judges each sweep at the
    // start of the next one, which is not going to run).
    if (!t_current) column_log_sums(inv_eps);
    row_log_sums(inv_eps);
    const Verdict verdict = judge(eps, inv_eps, tol, final_stage);
    return verdict != Verdict::kFinished;
  }

  // K_ij e^{(f_i - fa_i)/eps} e^{(g_j - ga_j)/eps} is the plan entry: n + m exponentials instead
  // of n m. The two scalings are below e^kAbsorbLog each, so a product above kProductExact comes
  // from an entry of K far above the range where the vectorised exp clamps underflows (e^-709);
  // smaller entries are computed directly, and exactly 0 below DBL_MIN as everywhere else.
  void form_plan_from_kernel(double inv_eps) {
    const int blocks = block_count(C_.cols(), kColBlock);
    if (!kernel_ready_ || kernel_eps_inv_ != inv_eps) {
      for_blocks(blocks, [&](int block) {
        for (Index j = block * kColBlock; j < std::min(C_.cols(), (block + 1) * kColBlock); ++j) {
          K_.col(j).array() = plan_column(j, inv_eps);
        }
      });
      return;
    }
    constexpr double kProductExact = 1e-250;
    buf_n_.array() = ((f_ - fa_).array() * inv_eps).exp();
    buf_m_.array() = ((g_ - ga_).array() * inv_eps).exp();
    for_blocks(blocks, [&](int block) {
      for (Index j = block * kColBlock; j < std::min(C_.cols(), (block + 1) * kColBlock); ++j) {
        K_.col(j).array() *= buf_n_.array() * buf_m_[j];
        if (K_.col(j).minCoeff() >= kProductExact) continue;
        for (Index i = 0; i < C_.rows(); ++i) {
          if (K_(i, j) >= kProductExact) continue;
          const double x = (f_[i] + g_[j] - C_(i, j)) * inv_eps;
          K_(i, j) = x < kLogSmallestNormal ? 0.0 : std::exp(x);
        }
      }
    });
  }

  template <typename Task>
  void for_blocks(int count, Task&& task) {
    if (pool_) {
      pool_->parallel_for(count, std::ref(task));  // a reference: no allocation per call
    } else {
      for (int k = 0; k < count; ++k) task(k);
    }
  }

  enum class Verdict { kContinue, kStageDone, kFinished };
  // The stopping test on the current potentials (s_ and t_ up to date at eps).
  Verdict judge(double eps, double inv_eps, double tol, bool final_stage) {
    const double residual = unbalanced_ ? optimality_residual(eps, inv_eps) : marginal_residual(inv_eps);
    if (!std::isfinite(residual)) {
      result_.status = Status::kNumericalFailure;
      result_.message = "numerical_failure: non-finite residual at sweep " + std::to_string(iterations_);
      return Verdict::kFinished;
    }
    record(residual);
    const bool on_gap = residual > tol && final_stage && options_.gap_tol > 0.0 && gap_within_tol(inv_eps);
    if (residual > tol && !on_gap) return Verdict::kContinue;
    if (!final_stage) return Verdict::kStageDone;
    result_.status = Status::kConverged;
    char text[96];
    std::snprintf(text, sizeof text, "converged: residual %.3g after %d sweeps", residual, iterations_);
    result_.message = text;
    if (on_gap) result_.message += " (the certified gap is within gap_tol)";
    return Verdict::kFinished;
  }

  // SolverOptions::gap_tol on the current potentials (s_ and t_ up to date at reg). Unbalanced: the
  // plan exp((f + g - C) / reg) has row sums e^{f / reg + s} and column sums e^{g / reg + t}, so its
  // certificate takes O(n + m) (objective.h unbalanced_gap_of_potentials); balanced: the shared
  // evaluator's, on the plan formed in gap_plan_.
  bool gap_within_tol(double inv_eps) {
    if (unbalanced_) {
      buf_n_.array() = (f_.array() * inv_eps + s_.array()).exp();
      buf_m_.array() = (g_.array() * inv_eps + t_.array()).exp();
      const GapOfPotentials certificate = unbalanced_gap_of_potentials(problem_, f_, g_, buf_n_, buf_m_);
      return certificate.gap <= options_.gap_tol * std::max(1.0, std::abs(certificate.objective));
    }
    gap_plan_.resize(C_.rows(), C_.cols());
    for (Index j = 0; j < C_.cols(); ++j) gap_plan_.col(j).array() = plan_column(j, inv_eps);
    gap_potentials_.f = f_;
    gap_potentials_.g = g_;
    return meets_gap_tol(evaluate_plan(problem_, gap_plan_, &gap_potentials_), options_.gap_tol);
  }

  // The kernel-domain path keeps K = exp((fa + ga - C) / eps) for potentials fa, ga absorbed at
  // some sweep; a half sweep is then one matrix-vector product, sum_j K_ij e^{(g_j - ga_j)/eps},
  // instead of n m exponentials. K is rebuilt ("absorption") when the scalings e^{(f - fa)/eps}
  // grow past e^kAbsorbLog, at a new eps, or when a sum under- or overflowed (that half sweep
  // then runs in the log domain).
  void row_log_sums(double inv_eps) {
    if (!use_kernel_) {
      column_lse(Ct_, g_, inv_eps, s_, buf_m_);
      return;
    }
    if (kernel_ready_) {
      buf_m_.array() = ((g_ - ga_).array() * inv_eps).exp();
      // Column blocks read K contiguously; their partial sums are added in block order.
      for_blocks(block_count(K_.cols(), kColBlock), [&](int block) {
        const Index first = block * kColBlock;
        const Index cols = std::min(kColBlock, K_.cols() - first);
        partial_sums_.col(block).noalias() = K_.middleCols(first, cols) * buf_m_.segment(first, cols);
      });
      s_ = partial_sums_.rowwise().sum();
      if (sums_usable(s_)) {
        s_.array() = s_.array().log() - fa_.array() * inv_eps;
        return;
      }
      kernel_ready_ = false;
    }
    ++log_domain_half_sweeps_;
    row_lse(C_, g_, inv_eps, s_, buf_n_);
  }

  void column_log_sums(double inv_eps) {
    if (use_kernel_ && kernel_ready_) {
      buf_n_.array() = ((f_ - fa_).array() * inv_eps).exp();
      for_blocks(block_count(K_.cols(), kColBlock), [&](int block) {
        const Index first = block * kColBlock;
        const Index cols = std::min(kColBlock, K_.cols() - first);
        t_.segment(first, cols).noalias() = K_.middleCols(first, cols).transpose() * buf_n_;
      });
      if (sums_usable(t_)) {
        t_.array() = t_.array().log() - ga_.array() * inv_eps;
        return;
      }
      kernel_ready_ = false;
    }
    if (use_kernel_) ++log_domain_half_sweeps_;
    column_lse(C_, f_, inv_eps, t_, buf_n_);
  }

  static bool sums_usable(const VectorXd& sums) {
    return sums.minCoeff() > 1e-280 && sums.maxCoeff() < 1e280;
  }

  void maintain_kernel(double inv_eps) {
    if (kernel_ready_ && kernel_eps_inv_ == inv_eps &&
        ((f_ - fa_).cwiseAbs().maxCoeff() * inv_eps) < kAbsorbLog &&
        ((g_ - ga_).cwiseAbs().maxCoeff() * inv_eps) < kAbsorbLog) {
      return;
    }
    fa_ = f_;
    ga_ = g_;
    for_blocks(block_count(C_.cols(), kColBlock), [&](int block) {
      for (Index j = block * kColBlock; j < std::min(C_.cols(), (block + 1) * kColBlock); ++j) {
        K_.col(j).array() = ((fa_.array() + ga_[j] - C_.col(j).array()) * inv_eps).exp();
      }
    });
    kernel_eps_inv_ = inv_eps;
    kernel_ready_ = true;
    ++absorptions_;
  }

  std::string domain_note() const {
    if (!use_kernel_) return " (log domain)";
    return " (kernel domain, " + std::to_string(absorptions_) + " absorptions, " +
           std::to_string(log_domain_half_sweeps_) + " half sweeps in the log domain)";
  }

  // objective.h's unbalanced residual from the potentials: the stationarity of entry (i, j) is
  // alpha_i + gamma_j with alpha_i = f_i + rho_a log(r_i / a_i), gamma_j likewise.
  double optimality_residual(double eps, double inv_eps) {
    buf_n_.array() = f_.array() + problem_.reg_m_a * (f_.array() * inv_eps + s_.array() - log_a_);
    buf_m_.array() = g_.array() + problem_.reg_m_b * (g_.array() * inv_eps + t_.array() - log_b_);
    const double high = buf_n_.maxCoeff() + buf_m_.maxCoeff();
    const double low = buf_n_.minCoeff() + buf_m_.minCoeff();
    return std::max(std::abs(high), std::abs(low)) / eps;
  }

  double marginal_residual(double inv_eps) {
    const double row_error = ((f_.array() * inv_eps + s_.array()).exp() - problem_.a.array()).abs().sum();
    const double col_error = ((g_.array() * inv_eps + t_.array()).exp() - problem_.b.array()).abs().sum();
    return (row_error + col_error) / mass_a_;
  }

  std::string iteration_limit_message() const {
    std::ostringstream message;
    message << "iteration_limit: residual " << short_number(last_residual_) << " after " << iterations_
            << " sweeps (tol " << short_number(options_.tol) << ")";
    if (best_residual_iteration_ < iterations_ * 9 / 10) {
      message << "; stalled since sweep " << best_residual_iteration_ << " near "
              << short_number(best_residual_)
              << ", likely the floating-point floor of the residual (about "
                 "(1 + reg_m/reg) * 1e-16 * |f|/reg)";
    }
    return message.str();
  }

  void record(double residual) {
    last_residual_ = residual;
    if (residual < best_residual_ * 0.99) {
      best_residual_ = residual;
      best_residual_iteration_ = iterations_;
    }
    if (options_.trace) result_.trace.push_back({iterations_, residual, clock_.elapsed_s()});
  }

  const OtProblem& problem_;
  const SinkhornSettings& settings_;
  const bool translate_;
  const std::optional<bool> epsilon_scaling_;
  const SolverOptions& options_;
  const SolveClock& clock_;
  OtResult& result_;
  const bool unbalanced_;
  const bool use_kernel_;
  const MatrixXd& C_;
  MatrixXd Ct_;                     // log domain: C^T, so that both sweeps read contiguous columns
  MatrixXd K_;                      // kernel domain: exp((fa + ga - C) / eps)
  MatrixXd partial_sums_;           // kernel domain: column block k's share of K v in column k
  std::optional<ThreadPool> pool_;  // kernel domain with threads > 1
  VectorXd fa_, ga_;
  double kernel_eps_inv_ = 0.0;
  bool kernel_ready_ = false;
  int absorptions_ = 0;
  int log_domain_half_sweeps_ = 0;
  const Eigen::ArrayXd log_a_;
  const Eigen::ArrayXd log_b_;
  const double mass_a_ = problem_.a.sum();
  VectorXd f_, g_, s_, t_, buf_n_, buf_m_;
  MatrixXd gap_plan_;          // balanced gap_tol: the plan of the current potentials
  Potentials gap_potentials_;  // and its potentials
  int iterations_ = 0;
  double last_residual_ = kInf;
  double best_residual_ = kInf;
  int best_residual_iteration_ = 0;
};

// The keys both variants state.
template <typename Settings>
void add_shared_keys(core::Schema<Settings>& s) {
  using S = Settings;
  s.template choice<SweepDomain>(
      "domain", [](S& x) -> SweepDomain& { return x.domain; },
      {{SweepDomain::kAuto, "auto"}, {SweepDomain::kLog, "log"}, {SweepDomain::kKernel, "kernel"}},
      "where sweeps are computed; auto: the kernel domain from " + std::to_string(kKernelMinEntries) +
          " entries");
  s.template integer<int>(
      "threads", [](S& x) -> int& { return x.threads; }, 1, 256,
      "threads for the kernel-domain sweeps; the plan is the same for any number");
  s.number(
      "epsilon_start", [](S& x) -> double& { return x.epsilon_start; }, {0.0, kInf, false, true},
      "epsilon scaling's first stage's reg; 0 = max(C) - min(C)");
  s.number(
      "epsilon_decay", [](S& x) -> double& { return x.epsilon_decay; }, {0.0, 0.999, true, false},
      "ratio of consecutive stages' reg");
  s.number(
      "epsilon_stage_tol", [](S& x) -> double& { return x.epsilon_stage_tol; }, core::positive(1e6),
      "tolerance of the intermediate stages");
}

Capabilities sinkhorn_capabilities(bool unbalanced) {
  Capabilities caps;
  caps.problem_classes = {unbalanced ? ProblemClass::kUnbalancedEntropic : ProblemClass::kBalancedEntropic};
  caps.summary = unbalanced ? "log-domain generalised scaling with translation-invariant steps"
                            : "log-domain Sinkhorn for the balanced entropic problem";
  caps.uses_warm_start = true;
  if (unbalanced) {
    caps.options = &unbalanced_sinkhorn_options_schema();
  } else {
    caps.options = &balanced_sinkhorn_options_schema();
  }
  return caps;
}

}  // namespace

const core::Schema<UnbalancedSinkhornSettings>& unbalanced_sinkhorn_options_schema() {
  using S = UnbalancedSinkhornSettings;
  static const core::Schema<S> schema = [] {
    core::Schema<S> s;
    s.flag(
        "translation_invariant", [](S& x) -> bool& { return x.translation_invariant; },
        "translation step after each sweep (Sejourne et al. 2022)");
    s.flag(
        "epsilon_scaling", [](S& x) -> bool& { return x.epsilon_scaling; },
        "solve a decreasing sequence of reg first");
    add_shared_keys(s);
    return s;
  }();
  return schema;
}

const core::Schema<BalancedSinkhornSettings>& balanced_sinkhorn_options_schema() {
  using S = BalancedSinkhornSettings;
  static const core::Schema<S> schema = [] {
    core::Schema<S> s;
    s.value<std::optional<bool>>(
        "epsilon_scaling", [](S& x) -> std::optional<bool>& { return x.epsilon_scaling; }, "flag or auto",
        "true | false | auto",
        "solve a decreasing sequence of reg first; auto: when (max C - min C) / reg > 708 (the kernel "
        "underflows)",
        [](const nlohmann::json& v, const std::string& where) -> std::optional<bool> {
          if (v.is_boolean()) return v.get<bool>();
          if (v == "auto") return std::nullopt;
          throw core::ConfigError(where + ": must be true, false or \"auto\" (got " + core::value_text(v) +
                                  ")");
        },
        [](const std::optional<bool>& x) { return x ? nlohmann::json(*x) : nlohmann::json("auto"); });
    add_shared_keys(s);
    return s;
  }();
  return schema;
}

SinkhornSolver::SinkhornSolver(Variant variant)
    : Solver(variant == Variant::kUnbalanced ? "sinkhorn_unbalanced" : "sinkhorn_balanced",
             sinkhorn_capabilities(variant == Variant::kUnbalanced)),
      unbalanced_(variant == Variant::kUnbalanced) {}

void SinkhornSolver::do_solve(const OtProblem& problem, const SolverOptions& options, const SolveClock& clock,
                              OtResult& result) const {
  if (unbalanced_) {
    const auto settings = backend_settings(unbalanced_sinkhorn_options_schema(), options);
    LogDomainScaling(problem, settings, settings.translation_invariant, settings.epsilon_scaling, options,
                     clock, result)
        .run();
  } else {
    const auto settings = backend_settings(balanced_sinkhorn_options_schema(), options);
    LogDomainScaling(problem, settings, /*translate=*/false, settings.epsilon_scaling, options, clock, result)
        .run();
  }
}

}  // namespace hipbot::solvers
