// Planning-step benchmarks in the planar maze (20 obstacles: 24 experts), one thread.
#include <benchmark/benchmark.h>

#include "blending/blenders.h"
#include "blending/panda_rollout.h"
#include "solvers/solver_registry.h"

namespace {

using namespace hipbot;

void plan_step(benchmark::State& state, const char* method, int horizon) {
  envs::MazeWorldConfig config;
  config.obstacles = 20;
  const envs::PlanarWorld world = envs::make_maze_world(config, 3);
  const blending::PlanarExpertBank bank;
  blending::RolloutCostParams cost;
  cost.horizon = horizon;
  const blending::PlanarRolloutEvaluator evaluator(bank, world.config(), cost);
  auto blender = blending::make_blender(method, evaluator, {});
  const blending::PlanningState s = blending::snapshot(world);
  Eigen::MatrixXd beta = Eigen::MatrixXd::Ones(evaluator.experts(s), 1);
  for (auto _ : state) {
    beta = blender->plan(s, beta);
    benchmark::DoNotOptimize(beta.data());
  }
  state.counters["experts"] = static_cast<double>(beta.rows());
  state.counters["plans_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                     benchmark::Counter::kIsRate);
}

void BM_HipbotPlanMaze20(benchmark::State& state) { plan_step(state, "hipbot", 10); }
BENCHMARK(BM_HipbotPlanMaze20)->Unit(benchmark::kMicrosecond);

void BM_HipbiPlanMaze20(benchmark::State& state) { plan_step(state, "hipbi", 50); }
BENCHMARK(BM_HipbiPlanMaze20)->Unit(benchmark::kMillisecond);

// The Panda box-to-box world with 3 constant-velocity obstacles: the cost matrix of the 8 + 4
// experts at h = 10 (12 rollouts), then the UOT plan on it; one thread. Issue target: >= 500 Hz.
void BM_HipbotPlanPanda3(benchmark::State& state) {
  envs::PandaWorldConfig config;
  config.obstacles = 3;
  config.motion = envs::ObstacleMotion::kConstantVelocity;
  const envs::PandaWorld world = envs::make_panda_box_world(envs::default_panda_model(), config, 3);
  const blending::PandaExpertBank bank;
  blending::PandaCostParams cost;
  cost.horizon = static_cast<int>(state.range(0));
  const blending::PandaRolloutEvaluator evaluator(bank, cost);
  solvers::OtProblem problem;
  problem.reg = 3.0;
  problem.reg_m_a = problem.reg_m_b = 1.0;
  problem.a = Eigen::VectorXd::Ones(blending::kPandaExperts);
  problem.b = Eigen::VectorXd::Ones(1);
  double total = 0.0;
  for (auto _ : state) {
    problem.C = evaluator.cost_matrix(world);
    const solvers::OtResult plan = solvers::SolverRegistry::instance().solve("sinkhorn_unbalanced", problem);
    total += plan.plan.sum();
    benchmark::DoNotOptimize(total);
  }
  state.counters["plans_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                     benchmark::Counter::kIsRate);
}
BENCHMARK(BM_HipbotPlanPanda3)->Arg(10)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
