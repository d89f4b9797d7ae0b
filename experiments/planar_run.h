#pragma once
// `hipbot run`: one episode in a planar world, its metrics as text or as one JSON line.

#include <cstdint>
#include <iosfwd>
#include <string>

#include "blending/planar_episode.h"

namespace hipbot::experiments {

// Everything one episode depends on; `hipbot run` fills it from a YAML config (run_config.h) and
// then from its command-line options.
struct PlanarRunSpec {
  std::string env = "box";  // box | maze
  bool dynamic = false;
  double obstacle_speed = 10.0;  // px/s when dynamic (the paper's "10-pixel velocity level")
  double obstacle_accel = 0.0;   // px/s^2 Brownian acceleration when dynamic (maze stress tests)
  std::string method = "hipbot";
  std::string solver = "sinkhorn_unbalanced";
  std::uint64_t seed = 7;
  envs::PlanarWorldConfig world;
  envs::BoxWorldConfig box;    // its `world` is replaced by the one above
  envs::MazeWorldConfig maze;  // likewise
  blending::PlanarExpertParams experts;
  blending::RolloutCostParams cost;
  blending::BlenderOptions blender;
  blending::EpisodeOptions episode;
  std::string trajectory_csv;  // empty: not written
  // hipbot only: every plan's OT problem, one `hipbot solve` JSON line each (for `hipbot agree`);
  // empty: not written.
  std::string record_costs_jsonl;
};

// Throws std::invalid_argument naming the field for unknown env/method/solver.
blending::EpisodeResult run_planar_episode(const PlanarRunSpec& spec);

std::string metrics_json(const PlanarRunSpec& spec, const blending::EpisodeMetrics& m);
void print_metrics(const PlanarRunSpec& spec, const blending::EpisodeMetrics& m, std::ostream& out);
void write_trajectory_csv(const blending::EpisodeResult& result, const std::string& path);

}  // namespace hipbot::experiments
