#pragma once
// The episode runner of the MEMA world: the controller loop of control_loop.h on a MemaWorld for
// its whole duration, acting with the MEMA expert bank's two-agent blend and planning on
// MemaRolloutEvaluator. Metrics: collisions, SAFE, each agent's mean tracking error
// (EpisodeMetrics::tracking_error), d2g = the mean of both, success = safe and both means within
// the world's tracking tolerance, planning rate.

#include <array>
#include <vector>

#include "blending/blenders.h"
#include "blending/control_loop.h"
#include "blending/mema_experts.h"
#include "blending/mema_rollout.h"
#include "envs/mema_world.h"

namespace hipbot::blending {

struct MemaTrajectoryPoint {
  double time;
  std::array<double, envs::kArms> tracking_error;  // m
  double torso;                                    // rad
  bool collision;
};

struct MemaEpisodeResult {
  EpisodeMetrics metrics;
  std::vector<MemaTrajectoryPoint> trajectory;  // with EpisodeOptions::record_trajectory
};

MemaEpisodeResult run_mema_episode(envs::MemaWorld world, const MemaExpertBank& bank,
                                   const MemaRolloutEvaluator& evaluator, Blender& blender,
                                   const EpisodeOptions& options);

}  // namespace hipbot::blending
