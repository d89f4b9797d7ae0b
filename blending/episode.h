#pragma once
// The controller loop and the episode runner of the planar worlds.
//
// The controller replans every `replan_every` steps and applies the latest beta in between.
// Modes: synchronous (the world waits for the planner), or asynchronous on a simulated clock:
// while a plan is computed, the world advances ceil(latency / dt) steps with the previous beta,
// where latency comes from the latency model (the measured wall time, the measured time times a
// slowdown factor, or a fixed value). Our planner is far faster than the paper's, so a fixed
// latency at the paper's rates (HiPBOT ~30 Hz, HiPBI ~2 Hz) is how its asynchronous rows are
// reproduced. Both modes are deterministic per seed except the measured-latency variants.
// kAsyncReal runs the planner in its own thread while the world steps at dt of wall time (times
// `real_time_factor`); it is not deterministic: what the planner sees depends on the machine.

#include <optional>
#include <string>
#include <vector>

#include "blending/blenders.h"
#include "blending/planar_experts.h"
#include "envs/planar_world.h"

namespace hipbot::blending {

enum class ExecutionMode { kSync, kAsyncSim, kAsyncReal };
std::string_view to_string(ExecutionMode mode);
std::optional<ExecutionMode> execution_mode_from_string(std::string_view text);

struct LatencyModel {
  enum class Kind { kMeasured, kScaled, kFixed } kind = Kind::kMeasured;
  double factor = 1.0;    // kScaled: measured * factor
  double fixed_s = 0.0;   // kFixed: this many seconds per plan
  double latency_s(double measured_s) const;
};

struct EpisodeOptions {
  int replan_every = 1;
  ExecutionMode mode = ExecutionMode::kSync;
  LatencyModel latency;
  double real_time_factor = 1.0;  // kAsyncReal: the world runs this many times faster than real time
  bool record_trajectory = false;
};

struct TrajectoryPoint {
  int step;
  double time;
  envs::Vec2 q, qdot;
  std::vector<envs::Vec2> obstacle_centres;
};

struct EpisodeMetrics {
  bool success = false;   // reached the goal without any collision step
  bool reached = false;   // reached the goal, regardless of collisions
  bool safe = false;      // no collision step
  int collisions = 0;     // steps in collision
  double d2g = 0.0;       // final distance to the goal, px
  int steps = 0;          // steps used; max_steps when the goal was not reached
  int plans = 0;
  int plan_fallbacks = 0;  // plans that failed; the previous beta stayed in force
  int plans_limited = 0;   // plans used although cut short (iteration, time limit, stall)
  int resolve_clamps = 0;  // singular values of the blended metric cut off by the pseudo-inverse
  double latency_mean_ms = 0.0;
  double latency_p95_ms = 0.0;
  double planning_hz = 0.0;  // 1 / mean latency (0 when nothing was planned)
};

struct EpisodeResult {
  EpisodeMetrics metrics;
  envs::Vec2 start, goal;
  double robot_radius = 0.0;
  std::vector<envs::PlanarObstacle> initial_obstacles;
  std::vector<TrajectoryPoint> trajectory;
};

EpisodeResult run_episode(envs::PlanarWorld world, const PlanarExpertBank& bank, Blender& blender,
                          const EpisodeOptions& options);

}  // namespace hipbot::blending
