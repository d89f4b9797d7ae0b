#include "blending/blenders.h"

#ifdef HIPBOT_HAVE_NLOPT
#include "blending/blackbox_blender.h"
#endif

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <numeric>
#include <stdexcept>

#include "solvers/solver_registry.h"

namespace hipbot::blending {

std::string_view to_string(CostNormalisation normalisation) {
  switch (normalisation) {
    case CostNormalisation::kNone: return "none";
    case CostNormalisation::kSubtractMin: return "subtract_min";
    case CostNormalisation::kDivideMax: return "divide_max";
  }
  return "unknown";
}

std::optional<CostNormalisation> cost_normalisation_from_string(std::string_view text) {
  for (auto n : {CostNormalisation::kNone, CostNormalisation::kSubtractMin, CostNormalisation::kDivideMax}) {
    if (to_string(n) == text) return n;
  }
  return std::nullopt;
}

Eigen::MatrixXd FixedBlender::plan(const PlanningProblem& problem, const Eigen::MatrixXd&) {
  return Eigen::MatrixXd::Ones(problem.experts(), problem.agents());
}

OtBlender::OtBlender(BlenderOptions options) : options_(std::move(options)) {}

Eigen::MatrixXd OtBlender::plan(const PlanningProblem& planning, const Eigen::MatrixXd& current) {
  const solvers::SolveClock clock(options_.time_limit_s);
  last_costs_ = planning.cost_matrix(current);
  Eigen::MatrixXd C = last_costs_;
  switch (options_.normalisation) {
    case CostNormalisation::kNone: break;
    case CostNormalisation::kSubtractMin: C.array() -= C.minCoeff(); break;
    case CostNormalisation::kDivideMax:
      if (C.maxCoeff() > 0.0) C /= C.maxCoeff();
      break;
  }
  problem_.C = std::move(C);
  problem_.a = Eigen::VectorXd::Constant(problem_.C.rows(), options_.expert_prior);
  problem_.b = Eigen::VectorXd::Constant(problem_.C.cols(), options_.agent_prior);
  problem_.reg = options_.reg;
  problem_.reg_m_a = problem_.reg_m_b = options_.reg_m;
  // The previous step's potentials are a good start while the expert set is the same.
  problem_.warm_start.reset();
  if (warm_ && warm_->f.size() == problem_.C.rows() && warm_->g.size() == problem_.C.cols()) {
    problem_.warm_start = warm_;
  }
  // The solver gets what the rollouts left of the plan's budget.
  solvers::SolverOptions solver_options;
  if (std::isfinite(options_.time_limit_s)) {
    solver_options.time_limit_s = options_.time_limit_s - clock.elapsed_s();
    if (solver_options.time_limit_s <= 0.0) {
      report_ = {PlanOutcome::kFellBack, "time_limit: the rollouts used the whole planning budget"};
      return current;
    }
  }
  const solvers::OtResult result =
      solvers::SolverRegistry::instance().solve(options_.solver, problem_, solver_options);
  using solvers::Status;
  const bool usable = result.plan.size() > 0 &&
                      (result.status == Status::kConverged || result.status == Status::kIterationLimit ||
                       result.status == Status::kTimeLimit || result.status == Status::kStalled);
  const std::string said = std::string(to_string(result.status)) + ": " + result.message;
  if (!usable) {
    report_ = {PlanOutcome::kFellBack, said};
    return current;
  }
  // An agent whose temperatures all underflowed has no blend at all (M = 0): keep the plan in force.
  if (!(result.plan.colwise().sum().array() > 0.0).all()) {
    report_ = {PlanOutcome::kFellBack, "the plan gives an agent no temperature above zero (" + said + ")"};
    return current;
  }
  report_ = result.converged() ? PlanReport{} : PlanReport{PlanOutcome::kLimited, said};
  warm_ = result.potentials;
  return result.plan;
}

namespace {

solvers::CrossEntropyOptions search_options(const BlenderOptions& options) {
  solvers::CrossEntropyOptions search;
  search.family = options.distribution == BlenderOptions::Distribution::kDirichlet
                      ? solvers::CrossEntropyOptions::Family::kDirichlet
                      : solvers::CrossEntropyOptions::Family::kLogNormal;
  search.population = std::max(1, options.population);
  search.elites = std::clamp(options.elites, 1, search.population);
  search.iterations = std::max(1, options.iterations);
  search.initial_spread = options.initial_spread;
  search.spread_floor = options.spread_floor;
  return search;
}

}  // namespace

CemBlender::CemBlender(BlenderOptions options)
    : options_(std::move(options)), search_(search_options(options_), options_.seed) {}

Eigen::MatrixXd CemBlender::plan(const PlanningProblem& problem, const Eigen::MatrixXd& current) {
  const int n = problem.experts();
  const int m = problem.agents();
  const bool dirichlet = options_.distribution == BlenderOptions::Distribution::kDirichlet;
  const Eigen::MatrixXd uniform =
      dirichlet ? Eigen::MatrixXd::Constant(n, m, 1.0 / n) : Eigen::MatrixXd::Ones(n, m);
  if (mean_.rows() != n || mean_.cols() != m) {
    mean_ = uniform;
  } else if (dirichlet) {
    mean_ = (1.0 - options_.warm_start_mix) * mean_ + options_.warm_start_mix * uniform;
  } else {  // towards 1 in log space
    mean_ = ((1.0 - options_.warm_start_mix) * mean_.array().log()).exp().matrix();
  }
  const solvers::SolveClock clock(options_.time_limit_s);
  const solvers::CrossEntropyOutcome outcome = search_.minimise(
      mean_, [&](const Eigen::MatrixXd& beta) { return problem.blended_cost(beta); },
      &clock);
  if (outcome.iterations == 0) {
    report_ = {PlanOutcome::kFellBack, "time_limit: no CEM round fitted in the planning budget"};
    return current;
  }
  mean_ = outcome.mean;
  last_cost_ = outcome.mean_value;
  report_ = outcome.out_of_time
                ? PlanReport{PlanOutcome::kLimited,
                             "time_limit: " + std::to_string(outcome.iterations) + " of " +
                                 std::to_string(options_.iterations) + " CEM rounds"}
                : PlanReport{};
  return mean_;
}

std::string validate(const BlenderOptions& options) {
  if (options.blackbox_algorithm != "bobyqa" && options.blackbox_algorithm != "cobyla") {
    return "blackbox.algorithm: unknown '" + options.blackbox_algorithm + "' (bobyqa or cobyla)";
  }
  if (options.blackbox_evaluations < 1) return "blackbox.evaluations: must be at least 1";
  if (!(options.blackbox_lower_log < 0.0)) return "blackbox.lower_log_beta: must be < 0";
  if (!(options.blackbox_initial_step > 0.0)) return "blackbox.initial_step: must be > 0";
  if (!(options.time_limit_s > 0.0)) return "planner_time_limit_ms: must be > 0";
  return {};
}

namespace {
std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}
std::map<std::string, BlenderFactory>& registry() {
  static std::map<std::string, BlenderFactory> factories{
      {"rmpflow", [](const BlenderOptions&) { return std::unique_ptr<Blender>(new FixedBlender()); }},
      {"hipbot", [](const BlenderOptions& o) { return std::unique_ptr<Blender>(new OtBlender(o)); }},
      {"hipbi", [](const BlenderOptions& o) { return std::unique_ptr<Blender>(new CemBlender(o)); }},
#ifdef HIPBOT_HAVE_NLOPT
      {"nlopt_blackbox",
       [](const BlenderOptions& o) { return std::unique_ptr<Blender>(new BlackboxBlender(o)); }},
#endif
  };
  return factories;
}
}  // namespace

std::unique_ptr<Blender> make_blender(const std::string& name, const BlenderOptions& options) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  auto it = registry().find(name);
  if (it == registry().end()) {
    std::string known;
    for (const auto& [key, factory] : registry()) known += (known.empty() ? "" : ", ") + key;
    throw std::invalid_argument("method: unknown blender '" + name + "' (known: " + known + ")");
  }
  return it->second(options);
}

std::vector<std::string> blender_names() {
  std::lock_guard<std::mutex> lock(registry_mutex());
  std::vector<std::string> names;
  for (const auto& [key, factory] : registry()) names.push_back(key);
  return names;
}

void register_blender(const std::string& name, BlenderFactory factory) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  if (!registry().emplace(name, std::move(factory)).second) {
    throw std::invalid_argument("register_blender: '" + name + "' is already registered");
  }
}

}  // namespace hipbot::blending
