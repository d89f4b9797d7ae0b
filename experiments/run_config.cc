#include "experiments/run_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <set>
#include <sstream>

namespace hipbot::experiments {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One YAML mapping, read key by key; finish() refuses the keys nobody read.
class Section {
 public:
  Section(const YAML::Node& node, std::string path) : node_(node), path_(std::move(path)) {
    if (node_ && !node_.IsMap()) fail("", "must be a mapping of keys to values");
  }

  void number(const char* key, double& value, double min_exclusive, double max_inclusive) {
    const YAML::Node item = get(key);
    if (!item) return;
    double x;
    if (!item.IsScalar() || !YAML::convert<double>::decode(item, x) || std::isnan(x)) {
      fail(key, "must be a number");
    }
    if (!(x > min_exclusive && x <= max_inclusive)) {
      std::ostringstream range;
      range << "must be in (" << min_exclusive << ", " << max_inclusive << "] (got " << x << ")";
      fail(key, range.str());
    }
    value = x;
  }
  void non_negative(const char* key, double& value) { number(key, value, -1e-300, kInf); }
  void positive(const char* key, double& value) { number(key, value, 0.0, kInf); }

  template <typename Int>
  void integer(const char* key, Int& value, long long min_inclusive, long long max_inclusive) {
    const YAML::Node item = get(key);
    if (!item) return;
    long long x;
    if (!item.IsScalar() || !YAML::convert<long long>::decode(item, x)) fail(key, "must be an integer");
    if (x < min_inclusive || x > max_inclusive) {
      fail(key, "must be in [" + std::to_string(min_inclusive) + ", " + std::to_string(max_inclusive) +
                    "] (got " + std::to_string(x) + ")");
    }
    value = static_cast<Int>(x);
  }
  void flag(const char* key, bool& value) {
    const YAML::Node item = get(key);
    if (!item) return;
    bool x;
    if (!item.IsScalar() || !YAML::convert<bool>::decode(item, x)) fail(key, "must be true or false");
    value = x;
  }
  void text(const char* key, std::string& value, std::initializer_list<const char*> allowed = {}) {
    const YAML::Node item = get(key);
    if (!item) return;
    if (!item.IsScalar()) fail(key, "must be a string");
    const std::string x = item.as<std::string>();
    if (allowed.size() > 0) {
      std::string list;
      bool ok = false;
      for (const char* a : allowed) {
        list += (list.empty() ? "" : ", ") + std::string(a);
        ok |= x == a;
      }
      if (!ok) fail(key, "unknown value '" + x + "' (one of " + list + ")");
    }
    value = x;
  }
  Section child(const char* key) { return Section(get(key), full(key)); }

  void finish() const {
    if (!node_) return;
    for (const auto& entry : node_) {
      const std::string key = entry.first.as<std::string>();
      if (read_.count(key) == 0) {
        std::string known;
        for (const auto& k : read_) known += (known.empty() ? "" : ", ") + k;
        fail_key(key, "unknown key (known here: " + known + ")");
      }
    }
  }

 private:
  YAML::Node get(const char* key) {
    read_.insert(key);
    // Const access: a missing key reads as undefined instead of being inserted as null.
    const YAML::Node& node = node_;
    return node ? node[key] : YAML::Node(YAML::NodeType::Undefined);
  }
  std::string full(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  [[noreturn]] void fail(const std::string& key, const std::string& reason) const {
    throw ConfigError((key.empty() ? (path_.empty() ? std::string("config") : path_) : full(key)) +
                      ": " + reason);
  }
  [[noreturn]] void fail_key(const std::string& key, const std::string& reason) const {
    throw ConfigError(full(key) + ": " + reason);
  }

  YAML::Node node_;
  std::string path_;
  std::set<std::string> read_;
};

void apply_run_config_node(const YAML::Node& root, RunSpec& spec);

}  // namespace

void apply_run_config(const std::string& yaml_text, RunSpec& spec) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& error) {
    throw ConfigError(std::string("config: malformed YAML: ") + error.what());
  }
  if (!root || root.IsNull()) return;  // an empty file changes nothing
  try {
    apply_run_config_node(root, spec);
  } catch (const YAML::Exception& error) {
    // A shape the readers do not check (a mapping used as a key, ...) is refused like the rest.
    throw ConfigError(std::string("config: unexpected YAML shape: ") + error.what());
  }
}

namespace {

void apply_run_config_node(const YAML::Node& root, RunSpec& spec) {
  RunSpec s = spec;  // all or nothing: spec is untouched when a key is refused
  Section top(root, "");
  top.text("env", s.env, {"box", "maze", "panda", "mema"});
  top.flag("dynamic", s.dynamic);
  top.non_negative("obstacle_speed", s.obstacle_speed);
  top.non_negative("obstacle_accel", s.obstacle_accel);
  top.text("method", s.method);
  top.text("solver", s.solver);
  top.integer("seed", s.seed, 0, std::numeric_limits<long long>::max());

  Section world = top.child("world");
  world.positive("width", s.world.width);
  world.positive("height", s.world.height);
  world.non_negative("robot_radius", s.world.robot_radius);
  world.positive("dt", s.world.dt);
  world.integer("max_steps", s.world.max_steps, 1, 10'000'000);
  world.non_negative("goal_tolerance", s.world.goal_tolerance);
  world.finish();

  Section box = top.child("box");
  box.positive("width", s.box.box_size.x());
  box.positive("height", s.box.box_size.y());
  box.non_negative("start_offset", s.box.start_offset);
  box.non_negative("goal_offset", s.box.goal_offset);
  box.non_negative("lateral_jitter", s.box.lateral_jitter);
  box.non_negative("travel", s.box.box_travel);
  box.finish();

  Section maze = top.child("maze");
  maze.integer("obstacles", s.maze.obstacles, 0, 1000);
  maze.positive("min_radius", s.maze.min_radius);
  maze.positive("max_radius", s.maze.max_radius);
  maze.positive("start_goal_distance", s.maze.start_goal_distance);
  maze.non_negative("clear_radius", s.maze.clear_radius);
  maze.finish();
  if (s.maze.max_radius < s.maze.min_radius) {
    throw ConfigError("maze.max_radius: must be >= maze.min_radius");
  }

  Section panda = top.child("panda");
  panda.positive("dt", s.panda.dt);
  panda.integer("max_steps", s.panda.max_steps, 1, 10'000'000);
  panda.positive("goal_tolerance", s.panda.goal_tolerance);
  panda.integer("obstacles", s.panda.obstacles, 0, 50);
  std::string motion = s.panda_dynamic_motion == envs::ObstacleMotion::kMixed ? "mixed" : "constant_velocity";
  panda.text("dynamic_motion", motion, {"constant_velocity", "mixed"});
  s.panda_dynamic_motion =
      motion == "mixed" ? envs::ObstacleMotion::kMixed : envs::ObstacleMotion::kConstantVelocity;
  panda.positive("obstacle_radius", s.panda.obstacle_radius);
  panda.non_negative("obstacle_speed", s.panda.obstacle_speed);
  Section panda_cost = panda.child("cost");
  panda_cost.non_negative("goal_weight", s.panda_cost.goal_weight);
  panda_cost.non_negative("collision_weight", s.panda_cost.collision_weight);
  panda_cost.positive("collision_length", s.panda_cost.collision_length);
  panda_cost.positive("rollout_dt", s.panda_cost.rollout_dt);
  panda_cost.finish();
  Section panda_experts = panda.child("experts");
  Section panda_goal = panda_experts.child("goal");
  panda_goal.non_negative("gain", s.panda_experts.goal.gain);
  panda_goal.positive("w_u", s.panda_experts.goal.w_u);
  panda_goal.finish();
  Section panda_collision = panda_experts.child("collision");
  panda_collision.positive("epsilon", s.panda_experts.collision.epsilon);
  panda_collision.non_negative("alpha", s.panda_experts.collision.alpha);
  panda_collision.non_negative("eta", s.panda_experts.collision.eta);
  panda_collision.finish();
  Section panda_curl = panda_experts.child("curl");
  panda_curl.non_negative("gain", s.panda_experts.curl.gain);
  panda_curl.finish();
  panda_experts.positive("collision_cutoff", s.panda_experts.collision_cutoff);
  panda_experts.finish();
  panda.finish();

  Section mema = top.child("mema");
  mema.positive("dt", s.mema.dt);
  mema.integer("max_steps", s.mema.max_steps, 1, 10'000'000);
  mema.non_negative("reference_offset_y", s.mema.reference_offset_y);
  mema.positive("reference_radius", s.mema.reference_radius);
  mema.positive("reference_period", s.mema.reference_period);
  mema.positive("obstacle_radius", s.mema.obstacle_radius);
  mema.non_negative("obstacle_speed", s.mema.obstacle_speed);
  mema.non_negative("obstacle_travel", s.mema.obstacle_travel);
  mema.non_negative("seed_jitter", s.mema.seed_jitter);
  mema.positive("tracking_tolerance", s.mema.tracking_tolerance);
  std::string combination(blending::to_string(s.mema_cost.combination));
  mema.text("combination", combination, {"argmin", "paper_sum"});
  s.mema_cost.combination =
      combination == "argmin" ? blending::AgentCombination::kArgmin : blending::AgentCombination::kPaperSum;
  Section mema_cost = mema.child("cost");
  mema_cost.non_negative("tracking_weight", s.mema_cost.tracking_weight);
  mema_cost.non_negative("collision_weight", s.mema_cost.collision_weight);
  mema_cost.positive("collision_length", s.mema_cost.collision_length);
  mema_cost.positive("rollout_dt", s.mema_cost.rollout_dt);
  mema_cost.finish();
  mema.finish();

  Section experts = top.child("experts");
  experts.positive("length_unit", s.experts.length_unit);
  Section goal = experts.child("goal");
  goal.positive("w_u", s.experts.goal.w_u);
  goal.positive("w_l", s.experts.goal.w_l);
  goal.positive("sigma", s.experts.goal.sigma);
  goal.positive("alpha", s.experts.goal.alpha);
  goal.non_negative("gain", s.experts.goal.gain);
  goal.non_negative("eta", s.experts.goal.eta);
  goal.finish();
  Section damper = experts.child("damper");
  damper.positive("metric", s.experts.damper.metric);
  damper.non_negative("gain", s.experts.damper.gain);
  damper.finish();
  Section curl = experts.child("curl");
  curl.non_negative("gain", s.experts.curl.gain);
  curl.non_negative("damping", s.experts.curl.damping);
  curl.positive("length", s.experts.curl.length);
  curl.finish();
  Section collision = experts.child("collision");
  collision.positive("epsilon", s.experts.collision.epsilon);
  collision.non_negative("alpha", s.experts.collision.alpha);
  collision.non_negative("eta", s.experts.collision.eta);
  collision.finish();
  experts.finish();

  Section cost = top.child("cost");
  cost.integer("horizon", s.cost.horizon, 1, 100000);
  cost.non_negative("goal_weight", s.cost.goal_weight);
  cost.non_negative("collision_weight", s.cost.collision_weight);
  cost.positive("collision_length", s.cost.collision_length);
  std::string policy(envs::to_string(s.cost.policy));
  cost.text("policy", policy, {"individual", "emphasised"});
  s.cost.policy = *envs::rollout_policy_from_string(policy);
  cost.positive("emphasis", s.cost.emphasis);
  cost.integer("threads", s.cost.threads, 1, 256);
  cost.finish();

  Section hipbot = top.child("hipbot");
  hipbot.positive("reg", s.blender.reg);
  hipbot.positive("reg_m", s.blender.reg_m);
  hipbot.positive("expert_prior", s.blender.expert_prior);
  hipbot.positive("agent_prior", s.blender.agent_prior);
  std::string normalisation(blending::to_string(s.blender.normalisation));
  hipbot.text("normalisation", normalisation, {"none", "subtract_min", "divide_max"});
  s.blender.normalisation = *blending::cost_normalisation_from_string(normalisation);
  hipbot.finish();

  Section hipbi = top.child("hipbi");
  std::string distribution =
      s.blender.distribution == blending::BlenderOptions::Distribution::kDirichlet ? "dirichlet" : "lognormal";
  hipbi.text("distribution", distribution, {"dirichlet", "lognormal"});
  s.blender.distribution = distribution == "dirichlet" ? blending::BlenderOptions::Distribution::kDirichlet
                                                       : blending::BlenderOptions::Distribution::kLogNormal;
  hipbi.integer("population", s.blender.population, 1, 100000);
  hipbi.integer("elites", s.blender.elites, 1, 100000);
  hipbi.integer("iterations", s.blender.iterations, 1, 10000);
  hipbi.non_negative("initial_spread", s.blender.initial_spread);
  hipbi.non_negative("spread_floor", s.blender.spread_floor);
  hipbi.number("warm_start_mix", s.blender.warm_start_mix, -1e-300, 1.0);
  hipbi.finish();
  if (s.blender.elites > s.blender.population) throw ConfigError("hipbi.elites: must be <= hipbi.population");

  Section blackbox = top.child("blackbox");
  blackbox.text("algorithm", s.blender.blackbox_algorithm, {"bobyqa", "cobyla"});
  blackbox.integer("evaluations", s.blender.blackbox_evaluations, 1, 1000000);
  blackbox.number("lower_log_beta", s.blender.blackbox_lower_log, -1e3, -1e-12);
  blackbox.positive("initial_step", s.blender.blackbox_initial_step);
  blackbox.finish();

  double planner_ms = s.blender.time_limit_s * 1e3;
  top.positive("planner_time_limit_ms", planner_ms);
  s.blender.time_limit_s = planner_ms * 1e-3;

  Section episode = top.child("episode");
  std::string mode(blending::to_string(s.episode.mode));
  episode.text("mode", mode, {"sync", "async-sim", "async-real"});
  s.episode.mode = *blending::execution_mode_from_string(mode);
  episode.integer("replan_every", s.episode.replan_every, 1, 100000);
  episode.positive("real_time_factor", s.episode.real_time_factor);
  Section latency = episode.child("latency");
  std::string model = "measured";
  if (s.episode.latency.kind == blending::LatencyModel::Kind::kScaled) model = "scaled";
  if (s.episode.latency.kind == blending::LatencyModel::Kind::kFixed) model = "fixed";
  latency.text("model", model, {"measured", "scaled", "fixed"});
  s.episode.latency.kind = model == "measured" ? blending::LatencyModel::Kind::kMeasured
                           : model == "scaled" ? blending::LatencyModel::Kind::kScaled
                                               : blending::LatencyModel::Kind::kFixed;
  latency.positive("factor", s.episode.latency.factor);
  double fixed_ms = s.episode.latency.fixed_s * 1e3;
  latency.non_negative("fixed_ms", fixed_ms);
  s.episode.latency.fixed_s = fixed_ms * 1e-3;
  latency.finish();
  episode.finish();

  top.finish();
  spec = s;
}

}  // namespace

void apply_run_config_file(const std::string& path, RunSpec& spec) {
  std::ifstream in(path);
  if (!in) throw ConfigError("config: cannot read '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  apply_run_config(text.str(), spec);
}

}  // namespace hipbot::experiments
