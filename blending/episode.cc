#include "blending/episode.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

namespace hipbot::blending {

std::string_view to_string(ExecutionMode mode) {
  return mode == ExecutionMode::kSync ? "sync" : "async-sim";
}

std::optional<ExecutionMode> execution_mode_from_string(std::string_view text) {
  if (text == "sync") return ExecutionMode::kSync;
  if (text == "async-sim") return ExecutionMode::kAsyncSim;
  return std::nullopt;
}

double LatencyModel::latency_s(double measured_s) const {
  switch (kind) {
    case Kind::kMeasured: return measured_s;
    case Kind::kScaled: return measured_s * factor;
    case Kind::kFixed: return fixed_s;
  }
  return measured_s;
}

EpisodeResult run_episode(envs::PlanarWorld world, const PlanarExpertBank& bank, Blender& blender,
                          const EpisodeOptions& options) {
  using Clock = std::chrono::steady_clock;
  EpisodeResult result;
  EpisodeMetrics& m = result.metrics;
  result.start = world.start();
  result.goal = world.goal();
  result.robot_radius = world.config().robot_radius;
  result.initial_obstacles = world.obstacles();
  const int n = bank.experts(static_cast<int>(world.obstacles().size()));
  Eigen::MatrixXd beta = Eigen::MatrixXd::Ones(n, 1);  // RMPflow's blend until the first plan
  std::optional<Eigen::MatrixXd> pending;
  int pending_ready_step = 0;
  std::vector<double> latencies;
  const double dt = world.config().dt;

  auto record = [&] {
    if (!options.record_trajectory) return;
    TrajectoryPoint p{world.state().step, world.state().time, world.state().q, world.state().qdot, {}};
    for (const auto& o : world.obstacles()) p.obstacle_centres.push_back(o.centre);
    result.trajectory.push_back(std::move(p));
  };
  record();
  while (!world.reached_goal() && !world.out_of_steps()) {
    const int step = world.state().step;
    if (pending && step >= pending_ready_step) {
      beta = *pending;
      pending.reset();
    }
    if (!pending && step % options.replan_every == 0) {
      const auto start = Clock::now();
      Eigen::MatrixXd planned = blender.plan(snapshot(world), beta);
      const double measured = std::chrono::duration<double>(Clock::now() - start).count();
      latencies.push_back(measured);
      ++m.plans;
      if (blender.last_status() != "ok") ++m.plan_fallbacks;
      if (options.mode == ExecutionMode::kSync) {
        beta = std::move(planned);
      } else {
        const int delay = static_cast<int>(std::ceil(options.latency.latency_s(measured) / dt - 1e-12));
        if (delay <= 0) {
          beta = std::move(planned);
        } else {
          pending = std::move(planned);
          pending_ready_step = step + delay;
        }
      }
    }
    const envs::Vec2 a = bank.action(beta.col(0), world.state().q, world.state().qdot, world.goal(),
                                     world.obstacles(), world.config().robot_radius);
    world.step(a);
    if (world.in_collision()) ++m.collisions;
    record();
  }
  m.reached = world.reached_goal();
  m.safe = m.collisions == 0;
  m.success = m.reached && m.safe;
  m.d2g = (world.state().q - world.goal()).norm();
  m.steps = m.reached ? world.state().step : world.config().max_steps;
  if (!latencies.empty()) {
    const double mean = std::accumulate(latencies.begin(), latencies.end(), 0.0) / latencies.size();
    std::vector<double> sorted = latencies;
    std::sort(sorted.begin(), sorted.end());
    const size_t p95 = std::min(sorted.size() - 1, static_cast<size_t>(std::ceil(0.95 * sorted.size())) - 1);
    m.latency_mean_ms = mean * 1e3;
    m.latency_p95_ms = sorted[p95] * 1e3;
    m.planning_hz = mean > 0.0 ? 1.0 / mean : 0.0;
  }
  return result;
}

}  // namespace hipbot::blending
