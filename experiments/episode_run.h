#pragma once
// `hipbot run`: one episode in a planar world (box, maze), the Panda box-to-box world or the
// two-arm MEMA world, its metrics as text or as one JSON line.

#include <cstdint>
#include <iosfwd>
#include <string>

#include "envs/mema/episode.h"
#include "envs/panda/episode.h"
#include "envs/planar/episode.h"

namespace hipbot::experiments {

// Everything one episode depends on; `hipbot run` fills it from a YAML config (run_config.h) and
// then from its command-line options.
struct RunSpec {
  std::string env = "box";  // box | maze | panda | mema
  bool dynamic = false;      // panda: obstacles move as panda_dynamic_motion says
  double obstacle_speed = 10.0;  // px/s when dynamic (the paper's "10-pixel velocity level")
  double obstacle_accel = 0.0;   // px/s^2 Brownian acceleration when dynamic (maze stress tests)
  std::string method = "hipbot";
  std::string solver = "sinkhorn_unbalanced";
  std::uint64_t seed = 7;
  envs::PlanarWorldConfig world;
  envs::BoxWorldConfig box;    // its `world` is replaced by the one above
  envs::MazeWorldConfig maze;  // likewise
  envs::PlanarExpertParams experts;
  envs::RolloutCostParams cost;  // panda: its horizon only
  envs::PandaWorldConfig panda;      // its motion is set from `dynamic`
  envs::ObstacleMotion panda_dynamic_motion = envs::ObstacleMotion::kConstantVelocity;
  envs::PandaCostParams panda_cost;  // its horizon is cost.horizon
  envs::PandaExpertParams panda_experts;
  envs::MemaWorldConfig mema;
  envs::MemaCostParams mema_cost;  // its horizon is cost.horizon
  blending::BlenderOptions blender;
  blending::EpisodeOptions episode;
  std::string trajectory_csv;  // empty: not written
  // hipbot only: every plan's OT problem, one `hipbot solve` JSON line each (for `hipbot agree`);
  // empty: not written.
  std::string record_costs_jsonl;
};

// Runs the episode; writes its trajectory when spec.trajectory_csv is set. Throws
// std::invalid_argument naming the field for unknown env/method/solver or an unwritable file.
blending::EpisodeMetrics run_spec_episode(const RunSpec& spec);

std::string metrics_json(const RunSpec& spec, const blending::EpisodeMetrics& m);
void print_metrics(const RunSpec& spec, const blending::EpisodeMetrics& m, std::ostream& out);

}  // namespace hipbot::experiments
