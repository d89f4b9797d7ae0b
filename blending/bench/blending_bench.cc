// Planning-step benchmarks in the planar maze (20 obstacles: 24 experts), one thread.
#include <benchmark/benchmark.h>

#include "blending/blenders.h"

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

}  // namespace

BENCHMARK_MAIN();
