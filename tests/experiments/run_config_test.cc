// The YAML config of `hipbot run`: the shipped defaults file equals the code's defaults, and bad
// files are refused naming the key, leaving the spec untouched.
#include <gtest/gtest.h>

#include <sstream>

#include "experiments/run_config.h"

namespace hipbot::experiments {
namespace {

std::string describe(const RunSpec& s) {
  // Every field the config can set, printed: equal text means equal specs.
  std::ostringstream o;
  o.precision(17);
  o << s.env << s.dynamic << s.obstacle_speed << s.obstacle_accel << s.method << s.solver << s.seed
    << s.world.width << s.world.height << s.world.robot_radius << s.world.dt << s.world.max_steps
    << s.world.goal_tolerance << s.box.box_size.transpose() << s.box.start_offset << s.box.goal_offset
    << s.box.lateral_jitter << s.box.box_travel << s.maze.obstacles << s.maze.min_radius << s.maze.max_radius
    << s.maze.start_goal_distance << s.maze.clear_radius << s.experts.length_unit
    << s.experts.goal.w_u << s.experts.goal.w_l << s.experts.goal.sigma << s.experts.goal.alpha
    << s.experts.goal.gain << s.experts.goal.eta << s.experts.damper.metric << s.experts.damper.gain
    << s.experts.curl.gain << s.experts.curl.damping << s.experts.curl.length
    << s.experts.collision.epsilon << s.experts.collision.alpha << s.experts.collision.eta
    << s.cost.horizon << s.cost.goal_weight << s.cost.collision_weight << s.cost.collision_length
    << static_cast<int>(s.cost.policy) << s.cost.emphasis << s.cost.threads << s.blender.reg
    << s.blender.reg_m << s.blender.expert_prior << s.blender.agent_prior
    << static_cast<int>(s.blender.normalisation) << static_cast<int>(s.blender.distribution)
    << s.blender.population << s.blender.elites << s.blender.iterations << s.blender.initial_spread
    << s.blender.spread_floor << s.blender.warm_start_mix << s.blender.blackbox_algorithm
    << s.blender.blackbox_evaluations << s.blender.blackbox_lower_log
    << s.blender.blackbox_initial_step << s.blender.time_limit_s
    << static_cast<int>(s.episode.mode) << s.episode.replan_every
    << s.episode.real_time_factor << static_cast<int>(s.episode.latency.kind)
    << s.episode.latency.factor << s.episode.latency.fixed_s << s.panda.dt << s.panda.max_steps
    << s.panda.goal_tolerance << s.panda.obstacles << static_cast<int>(s.panda_dynamic_motion)
    << s.panda.obstacle_radius << s.panda.obstacle_speed << s.panda_cost.goal_weight
    << s.panda_cost.collision_weight << s.panda_cost.collision_length << s.panda_cost.rollout_dt
    << s.panda_experts.goal.gain << s.panda_experts.goal.w_u << s.panda_experts.collision.epsilon
    << s.panda_experts.collision.alpha << s.panda_experts.collision.eta << s.panda_experts.curl.gain
    << s.panda_experts.collision_cutoff << s.mema.dt << s.mema.max_steps << s.mema.reference_offset_y
    << s.mema.reference_radius << s.mema.reference_period << s.mema.obstacle_radius << s.mema.obstacle_speed
    << s.mema.obstacle_travel << s.mema.seed_jitter << s.mema.tracking_tolerance
    << static_cast<int>(s.mema_cost.combination) << s.mema_cost.tracking_weight
    << s.mema_cost.collision_weight << s.mema_cost.collision_length << s.mema_cost.rollout_dt;
  return o.str();
}

TEST(RunConfig, DefaultsFileMatchesTheCode) {
  RunSpec from_file;
  apply_run_config_file(HIPBOT_SOURCE_DIR "/experiments/configs/run_defaults.yaml", from_file);
  EXPECT_EQ(describe(from_file), describe(RunSpec{}));
}

TEST(RunConfig, ValuesApply) {
  RunSpec spec;
  apply_run_config("env: maze\nmaze: {obstacles: 20}\ncost: {horizon: 15, policy: emphasised}\n"
                   "episode: {mode: async-sim, latency: {model: fixed, fixed_ms: 500}}\n", spec);
  EXPECT_EQ(spec.env, "maze");
  EXPECT_EQ(spec.maze.obstacles, 20);
  EXPECT_EQ(spec.cost.horizon, 15);
  EXPECT_EQ(spec.cost.policy, envs::RolloutPolicy::kEmphasised);
  EXPECT_EQ(spec.episode.mode, blending::ExecutionMode::kAsyncSim);
  EXPECT_EQ(spec.episode.latency.kind, blending::LatencyModel::Kind::kFixed);
  EXPECT_DOUBLE_EQ(spec.episode.latency.fixed_s, 0.5);
}

TEST(RunConfig, BadFilesNameTheKeyAndChangeNothing) {
  struct Case { const char* yaml; const char* key; };
  const Case cases[] = {
      {"horizon: 10", "horizon"},                       // unknown top-level key
      {"world: {dt: -1}", "world.dt"},                  // out of range
      {"world: {dt: fast}", "world.dt"},                // wrong type
      {"world: {max_steps: 2.5}", "world.max_steps"},   // not an integer
      {"world: 3", "world"},                            // not a mapping
      {"experts: {curl: {gian: 3}}", "experts.curl.gian"},
      {"env: mars", "env"},
      {"dynamic: maybe", "dynamic"},
      {"cost: {policy: greedy}", "cost.policy"},
      {"hipbi: {population: 4, elites: 6}", "hipbi.elites"},
      {"blackbox: {algorithm: nelder_mead}", "blackbox.algorithm"},
      {"blackbox: {evaluations: 0}", "blackbox.evaluations"},
      {"planner_time_limit_ms: 0", "planner_time_limit_ms"},
      {"maze: {min_radius: 30, max_radius: 20}", "maze.max_radius"},
      {"episode: {latency: {model: sometimes}}", "episode.latency.model"},
      {"panda: {obstacles: 99}", "panda.obstacles"},
      {"panda: {dynamic_motion: fast}", "panda.dynamic_motion"},
      {"panda: {cost: {rollout_dt: 0}}", "panda.cost.rollout_dt"},
      {"panda: {experts: {collision: {epsilon: -1}}}", "panda.experts.collision.epsilon"},
      {"mema: {combination: mean}", "mema.combination"},
      {"mema: {reference_radius: 0}", "mema.reference_radius"},
      {"mema: {cost: {trackng_weight: 1}}", "mema.cost.trackng_weight"},
      {"world: {dt: [1, 2", "config"},                  // malformed YAML
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.yaml);
    RunSpec spec;
    const std::string before = describe(spec);
    try {
      apply_run_config(c.yaml, spec);
      ADD_FAILURE() << "accepted";
    } catch (const ConfigError& error) {
      EXPECT_EQ(std::string(error.what()).rfind(std::string(c.key) + ":", 0), 0u) << error.what();
    }
    EXPECT_EQ(describe(spec), before);
  }
  RunSpec spec;
  EXPECT_THROW(apply_run_config_file("/nonexistent.yaml", spec), ConfigError);
}

}  // namespace
}  // namespace hipbot::experiments
