#pragma once
// The episode runner of the planar worlds: the controller loop of control_loop.h on a
// PlanarWorld, with the planar expert bank's blended action and HiPBOT's planar rollouts.

#include <vector>

#include "blending/blenders.h"
#include "blending/control_loop.h"
#include "blending/planar_experts.h"
#include "blending/rollout_evaluator.h"
#include "envs/planar_world.h"

namespace hipbot::blending {

struct TrajectoryPoint {
  int step;
  double time;
  envs::Vec2 q, qdot;
  std::vector<envs::Vec2> obstacle_centres;
};

struct EpisodeResult {
  EpisodeMetrics metrics;  // distances in px
  envs::Vec2 start, goal;
  double robot_radius = 0.0;
  std::vector<envs::PlanarObstacle> initial_obstacles;
  std::vector<TrajectoryPoint> trajectory;
};

// The blender plans on `evaluator`'s rollouts; the world acts with `bank`'s blend.
EpisodeResult run_episode(envs::PlanarWorld world, const PlanarExpertBank& bank,
                          const PlanarRolloutEvaluator& evaluator, Blender& blender,
                          const EpisodeOptions& options);

}  // namespace hipbot::blending
