#include "blending/episode.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <numeric>
#include <thread>

namespace hipbot::blending {

std::string_view to_string(ExecutionMode mode) {
  switch (mode) {
    case ExecutionMode::kSync: return "sync";
    case ExecutionMode::kAsyncSim: return "async-sim";
    case ExecutionMode::kAsyncReal: return "async-real";
  }
  return "unknown";
}

std::optional<ExecutionMode> execution_mode_from_string(std::string_view text) {
  for (auto mode : {ExecutionMode::kSync, ExecutionMode::kAsyncSim, ExecutionMode::kAsyncReal}) {
    if (to_string(mode) == text) return mode;
  }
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

namespace {

void count_outcome(const PlanReport& report, EpisodeMetrics& m) {
  if (report.outcome == PlanOutcome::kFellBack) ++m.plan_fallbacks;
  if (report.outcome == PlanOutcome::kLimited) ++m.plans_limited;
}

using Clock = std::chrono::steady_clock;

// What every mode records: the world, the trajectory, collision steps.
class EpisodeRecorder {
 public:
  EpisodeRecorder(const envs::PlanarWorld& world, const EpisodeOptions& options, EpisodeResult& result)
      : world_(world), options_(options), result_(result) {
    result.start = world.start();
    result.goal = world.goal();
    result.robot_radius = world.config().robot_radius;
    result.initial_obstacles = world.obstacles();
    record();
  }
  void after_step() {
    if (world_.in_collision()) ++result_.metrics.collisions;
    record();
  }
  void finish(std::vector<double> latencies) {
    EpisodeMetrics& m = result_.metrics;
    m.reached = world_.reached_goal();
    m.safe = m.collisions == 0;
    m.success = m.reached && m.safe;
    m.d2g = (world_.state().q - world_.goal()).norm();
    m.steps = m.reached ? world_.state().step : world_.config().max_steps;
    if (latencies.empty()) return;
    const double mean = std::accumulate(latencies.begin(), latencies.end(), 0.0) / latencies.size();
    std::sort(latencies.begin(), latencies.end());
    const size_t p95 = static_cast<size_t>(std::ceil(0.95 * latencies.size())) - 1;
    m.latency_mean_ms = mean * 1e3;
    m.latency_p95_ms = latencies[std::min(p95, latencies.size() - 1)] * 1e3;
    m.planning_hz = mean > 0.0 ? 1.0 / mean : 0.0;
  }

 private:
  void record() {
    if (!options_.record_trajectory) return;
    TrajectoryPoint p{world_.state().step, world_.state().time, world_.state().q, world_.state().qdot, {}};
    for (const auto& o : world_.obstacles()) p.obstacle_centres.push_back(o.centre);
    result_.trajectory.push_back(std::move(p));
  }
  const envs::PlanarWorld& world_;
  const EpisodeOptions& options_;
  EpisodeResult& result_;
};

envs::Vec2 blended_action(const PlanarExpertBank& bank, const envs::PlanarWorld& world,
                          const Eigen::MatrixXd& beta, EpisodeMetrics& m) {
  experts::ResolveReport report;
  const envs::Vec2 a = bank.action(beta.col(0), world.state().q, world.state().qdot, world.goal(),
                                   world.obstacles(), world.config().robot_radius, &report);
  m.resolve_clamps += report.clamped_singular_values;
  return a;
}

// The planner in its own thread; the world steps at dt of wall time.
void run_real_time(envs::PlanarWorld& world, const PlanarExpertBank& bank, Blender& blender,
                   const EpisodeOptions& options, EpisodeRecorder& recorder, Eigen::MatrixXd beta,
                   EpisodeMetrics& m, std::vector<double>& latencies) {
  std::mutex mutex;
  std::condition_variable stepped;
  PlanningState latest = snapshot(world);
  int latest_step = 0;
  Eigen::MatrixXd published = beta;
  bool stop = false;
  std::thread planner([&] {
    int last_plan_step = -options.replan_every;
    for (;;) {
      PlanningState state;
      Eigen::MatrixXd current;
      {
        std::unique_lock<std::mutex> lock(mutex);
        stepped.wait(lock, [&] { return stop || latest_step >= last_plan_step + options.replan_every; });
        if (stop) return;
        state = latest;
        current = published;
        last_plan_step = latest_step;
      }
      const auto start = Clock::now();
      Eigen::MatrixXd planned = blender.plan(state, current);
      const double measured = std::chrono::duration<double>(Clock::now() - start).count();
      std::lock_guard<std::mutex> lock(mutex);
      published = std::move(planned);
      latencies.push_back(measured);
      ++m.plans;
      count_outcome(blender.last_report(), m);
    }
  });
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(world.config().dt / options.real_time_factor));
  auto next = Clock::now();
  while (!world.reached_goal() && !world.out_of_steps()) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      beta = published;
    }
    world.step(blended_action(bank, world, beta, m));
    recorder.after_step();
    {
      std::lock_guard<std::mutex> lock(mutex);
      latest = snapshot(world);
      latest_step = world.state().step;
    }
    stepped.notify_one();
    next += period;
    std::this_thread::sleep_until(next);
  }
  {
    std::lock_guard<std::mutex> lock(mutex);
    stop = true;
  }
  stepped.notify_one();
  planner.join();
}

}  // namespace

EpisodeResult run_episode(envs::PlanarWorld world, const PlanarExpertBank& bank, Blender& blender,
                          const EpisodeOptions& options) {
  EpisodeResult result;
  EpisodeMetrics& m = result.metrics;
  EpisodeRecorder recorder(world, options, result);
  const int n = bank.experts(static_cast<int>(world.obstacles().size()));
  Eigen::MatrixXd beta = Eigen::MatrixXd::Ones(n, 1);  // RMPflow's blend until the first plan
  std::vector<double> latencies;
  if (options.mode == ExecutionMode::kAsyncReal) {
    run_real_time(world, bank, blender, options, recorder, beta, m, latencies);
    recorder.finish(std::move(latencies));
    return result;
  }
  std::optional<Eigen::MatrixXd> pending;
  int pending_ready_step = 0;
  const double dt = world.config().dt;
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
      count_outcome(blender.last_report(), m);
      const int delay = options.mode == ExecutionMode::kSync
                            ? 0
                            : static_cast<int>(std::ceil(options.latency.latency_s(measured) / dt - 1e-12));
      if (delay <= 0) {
        beta = std::move(planned);
      } else {
        pending = std::move(planned);
        pending_ready_step = step + delay;
      }
    }
    world.step(blended_action(bank, world, beta, m));
    recorder.after_step();
  }
  recorder.finish(std::move(latencies));
  return result;
}

}  // namespace hipbot::blending
