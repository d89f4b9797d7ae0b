#pragma once
// Blenders turn what the planner sees into temperatures beta (n experts x m agents).
//   rmpflow  FixedBlender: all beta = 1 (myopic RMPflow).
//   hipbot   OtBlender: beta = the UOT plan of the rollout cost matrix, any registered solver.
//   hipbi    CemBlender: cross-entropy search over beta scored by blended_cost (HiPBI-style),
//            with the sampler of solvers/cross_entropy.h that cem_uot also uses.
//   nlopt_blackbox  BlackboxBlender (blackbox_blender.h, built with NLopt): log beta optimised
//            directly on blended_cost by BOBYQA or COBYLA within an evaluation budget.
// Every blender honours BlenderOptions::time_limit_s per plan: it then returns its best beta so
// far and reports PlanOutcome::kLimited.
// Blenders are registered by name; experiments pick them by name.

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "blending/planning_problem.h"
#include "solvers/cross_entropy.h"
#include "solvers/ot_problem.h"

namespace hipbot::blending {

enum class CostNormalisation {
  kNone,         // the paper: C as rolled out, in px
  kSubtractMin,  // C - min C (only rescales beta for one agent; keeps exp(-C/reg) representable)
  kDivideMax,    // C / max C (costs in [0, 1]: reg becomes relative)
};
std::string_view to_string(CostNormalisation normalisation);
std::optional<CostNormalisation> cost_normalisation_from_string(std::string_view text);

struct BlenderOptions {
  // hipbot
  std::string solver = "sinkhorn_unbalanced";
  double reg = 3.0;    // lambda, in the units of the (normalised) cost
  double reg_m = 1.0;  // lambda_KL
  double expert_prior = 1.0;  // every entry of a (paper: n)
  double agent_prior = 1.0;   // every entry of b (paper: m)
  CostNormalisation normalisation = CostNormalisation::kNone;
  // hipbi
  enum class Distribution { kDirichlet, kLogNormal } distribution = Distribution::kDirichlet;
  int population = 30;
  int elites = 6;
  int iterations = 3;
  // Dirichlet: 1 / concentration; log-normal: std of log beta. 0.05 (concentration 20): on the
  // static box and maze, 20 seeds, h = 25 / 50, spread 1.0 succeeded 100 / 40 % (box) and
  // 40 / 35 % (maze), spread 0.05 100 / 100 % and 80 / 95 % (experiments at commit of this line).
  double initial_spread = 0.05;
  double spread_floor = 0.02;   // lower bound on the refitted spread; 0 allows a point mass
  // Warm start: each plan starts from the previous mean moved this far towards the uniform blend
  // (all temperatures equal). Without it a Dirichlet mean that reached a vertex (one expert) can
  // never leave it: its other concentrations vanish.
  double warm_start_mix = 0.1;
  // nlopt_blackbox: beta = exp(z), z in [blackbox_lower_log, 0]^n (blended_cost does not change
  // when beta is scaled, so the upper bound loses nothing).
  std::string blackbox_algorithm = "bobyqa";  // bobyqa | cobyla
  int blackbox_evaluations = 90;              // blended_cost calls per plan (hipbi: 30 x 3)
  double blackbox_lower_log = -7.0;
  double blackbox_initial_step = 1.0;         // NLopt's initial step in z
  std::uint64_t seed = 0;
  // Wall-time budget of one plan in seconds (all blenders); inf = none.
  double time_limit_s = std::numeric_limits<double>::infinity();
};

// How the last plan went: used as planned, used although cut short (an iteration or time
// limit), or not used (the blender fell back to the beta in force).
enum class PlanOutcome { kOk, kLimited, kFellBack };
struct PlanReport {
  PlanOutcome outcome = PlanOutcome::kOk;
  std::string message = "ok";
};

class Blender {
 public:
  virtual ~Blender() = default;
  // Temperatures (n x m) for `problem`; `current` is the beta in force (warm starts, fallback).
  // Not thread-safe: a blender keeps its own warm-start state.
  virtual Eigen::MatrixXd plan(const PlanningProblem& problem, const Eigen::MatrixXd& current) = 0;
  virtual const PlanReport& last_report() const = 0;
};

class FixedBlender final : public Blender {
 public:
  Eigen::MatrixXd plan(const PlanningProblem& problem, const Eigen::MatrixXd& current) override;
  const PlanReport& last_report() const override { return report_; }

 private:
  PlanReport report_;
};

class OtBlender final : public Blender {
 public:
  explicit OtBlender(BlenderOptions options);
  Eigen::MatrixXd plan(const PlanningProblem& problem, const Eigen::MatrixXd& current) override;
  const PlanReport& last_report() const override { return report_; }
  const Eigen::MatrixXd& last_cost_matrix() const { return last_costs_; }
  // The OT problem of the last plan, as handed to the solver (normalised costs, warm start).
  const solvers::OtProblem& last_problem() const { return problem_; }

 private:
  BlenderOptions options_;
  solvers::OtProblem problem_;
  std::optional<solvers::Potentials> warm_;
  Eigen::MatrixXd last_costs_;
  PlanReport report_;
};

class CemBlender final : public Blender {
 public:
  explicit CemBlender(BlenderOptions options);
  Eigen::MatrixXd plan(const PlanningProblem& problem, const Eigen::MatrixXd& current) override;
  const PlanReport& last_report() const override { return report_; }
  // blended_cost of the returned beta, as scored in the last plan.
  double last_cost() const { return last_cost_; }

 private:
  BlenderOptions options_;
  solvers::CrossEntropySearch search_;  // keeps its random stream across plans
  Eigen::MatrixXd mean_;  // warm start: the last plan's mean (Dirichlet: columns on the simplex)
  double last_cost_ = 0.0;
  PlanReport report_;
};


using BlenderFactory = std::function<std::unique_ptr<Blender>(const BlenderOptions&)>;
// Checks the options a blender reads; empty when valid, else "<section>.<field>: reason".
std::string validate(const BlenderOptions& options);

// Built-ins: rmpflow, hipbot, hipbi, nlopt_blackbox. Throws std::invalid_argument for an unknown
// name, listing the known ones.
std::unique_ptr<Blender> make_blender(const std::string& name, const BlenderOptions& options);
std::vector<std::string> blender_names();
void register_blender(const std::string& name, BlenderFactory factory);

}  // namespace hipbot::blending
