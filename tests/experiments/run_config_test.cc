// The run-config schema: the shipped defaults file is `hipbot config --defaults`, every key of
// it is accepted as it stands, and what is refused names the key.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "experiments/config_tree.h"
#include "experiments/run_config.h"

namespace hipbot::experiments {
namespace {

using nlohmann::json;

std::string refusal(const std::string& yaml) {
  try {
    resolve_run_config(parse_yaml_config(yaml, "config"));
  } catch (const ConfigError& error) {
    return error.what();
  }
  return "accepted";
}

TEST(RunConfig, ShippedDefaultsFileIsTheSchemasOutput) {
  std::ifstream in(HIPBOT_SOURCE_DIR "/experiments/configs/run_defaults.yaml");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), defaults_yaml())
      << "regenerate: hipbot config --defaults > experiments/configs/run_defaults.yaml";
}

TEST(RunConfig, AFullDefaultsFileIsAccepted) {
  const RunConfig spec = resolve_run_config(parse_yaml_config(defaults_yaml(), "defaults"));
  EXPECT_EQ(spec.settings.env, "box");
  EXPECT_EQ(spec.settings.method, "hipbot");
  EXPECT_EQ(spec.settings.horizon, 10);
}

TEST(RunConfig, KeysReachTheirSections) {
  const RunConfig spec = resolve_run_config(parse_yaml_config(
      "env: maze\nmaze: {obstacles: 20}\nrollout: {horizon: 15}\nplanner_time_limit_ms: 5\n", "config"));
  EXPECT_EQ(spec.config.at("maze").at("obstacles"), 20);
  EXPECT_EQ(spec.settings.horizon, 15);
  EXPECT_DOUBLE_EQ(spec.settings.planner_time_limit_ms, 5.0);
  // .inf survives the tree (a JSON round trip) where a key allows it.
  const RunConfig inf = resolve_run_config(
      json::parse(parse_yaml_config("hipbot: {reg_m: .inf, solver: sinkhorn_balanced}\n", "c").dump()));
  EXPECT_EQ(inf.blender_section.at("reg_m"), ".inf");
}

TEST(RunConfig, AWorldsBlenderDefaultsSitUnderTheRunsOwnSection) {
  // MEMA is tuned with hipbot.plan_memory 0.9; the blender's own default (0) holds elsewhere.
  const RunConfig mema = resolve_run_config(parse_yaml_config("env: mema\n", "config"));
  EXPECT_EQ(mema.blender_section.at("plan_memory"), 0.9);
  EXPECT_FALSE(
      resolve_run_config(parse_yaml_config("env: box\n", "config")).blender_section.contains("plan_memory"));
  // The run's section wins key by key and keeps the world's other defaults.
  const RunConfig paper =
      resolve_run_config(parse_yaml_config("env: mema\nhipbot: {plan_memory: 0, reg: 2}\n", "config"));
  EXPECT_EQ(paper.blender_section.at("plan_memory"), 0);
  EXPECT_EQ(paper.blender_section.at("reg"), 2);
  // Another method does not get hipbot's defaults, and its run is not refused for them.
  EXPECT_TRUE(
      resolve_run_config(parse_yaml_config("env: mema\nmethod: hipbi\n", "config")).blender_section.empty());
}

TEST(RunConfig, EveryWorldsBlenderDefaultsAreValidForTheirBlender) {
  for (const core::World* world : core::WorldRegistry::instance().entries()) {
    for (const auto& [blender, section] : world->info().blender_defaults.items()) {
      SCOPED_TRACE(world->info().name + ": " + blender);
      const blending::BlenderType* type = blending::BlenderRegistry::instance().find(blender);
      ASSERT_NE(type, nullptr);
      EXPECT_NO_THROW(type->parse(section, blender));
      EXPECT_NO_THROW(resolve_run_config({{"env", world->info().name}, {"method", blender}}));
    }
  }
}

TEST(RunConfig, RefusalsNameTheKey) {
  const std::pair<const char*, const char*> cases[] = {
      {"env: mars\n", "env: unknown world 'mars'"},
      {"method: hipbo\n", "method: unknown blender 'hipbo'"},
      {"box: {world: {dt: -1}}\n", "box.world.dt: must be in (0, 1]"},
      {"box: {world: {dt: .nan}}\n", "box.world.dt: must be a number"},
      {"box: {obstacle_speed: 1e308}\n", "box.obstacle_speed: must be in [0, 10000]"},
      {"box: {experts: {curl: {gain: .nan}}}\n", "box.experts.curl.gain: must be a number"},
      {"seed: -1\n", "seed: must be in [0, "},
      {"box: {width: 1}\nbox: {width: 2}\n", "box: duplicate key"},
      {"world: {dt: 0.1}\n", "world.dt: moved to box.world.dt"},
      {"solver: exact_lp\n", "solver: moved to hipbot.solver"},
      {"cost: {horizon: 5}\n", "cost.horizon: moved to rollout.horizon"},
      {"hipbot: {solver: exact_lp}\n",
       "hipbot.solver: 'exact_lp' does not solve unbalanced entropic problems"},
      {"hipbot: {solver: sinkhorn_balanced}\n", "hipbot.solver: 'sinkhorn_balanced' does not solve"},
      {"maze: {obstacles: 3}\n", "maze.obstacles: not used: the run's world is 'box'"},
      {"env: mema\nmema: {}\nbox: {dynamic: true}\n", "box.dynamic: not used"},
      {"env: panda\npanda: {obstacles: 51}\n", "panda.obstacles: must be in [0, 50]"},
      {"method: rmpflow\nrollout: {horizon: 5}\n", "rollout.horizon: not used: rmpflow does not plan"},
      {"hipbi: {population: 50}\n", "hipbi.population: not used: the run's method is 'hipbot'"},
      {"episode: {latency: {fixed_ms: 30}}\n", "episode.latency.fixed_ms: not used in mode sync"},
      {"box: {obstacle_speed: 20}\n", "box.obstacle_speed: not used with the section's other values"},
      {"hipbi: {elites: 40}\nmethod: hipbi\n", "hipbi.elites: must be <= population"},
      {"box: {world: 5}\n", "box.world: must be a mapping of keys to values"},
      {"box: {wdth: 5}\n", "box.wdth: unknown key"},
      // A key written with its dots (as `hipbot config --defaults` writes some) was not found
      // again by the unused-key check: a null dereference (found by fuzzing).
      {"episode: {mode: sync, latency.fixed_ms: 2.0}\n", "episode.latency.fixed_ms: not used in mode sync"},
      // Bytes that are not UTF-8 (found by fuzzing: the refusal itself threw nlohmann's type_error).
      {"box: {world: {dt: 1.0 \xae}}\n", "box.world.dt: not UTF-8 text"},
      {"box: {\xae: 1}\n", "box (a key): not UTF-8 text"},
  };
  for (const auto& [yaml, expected] : cases) {
    SCOPED_TRACE(yaml);
    const std::string said = refusal(yaml);
    EXPECT_EQ(said.rfind(expected, 0), 0u) << said;
  }
}

TEST(RunConfig, FindDottedFindsEveryLeafThatLeafKeysNames) {
  const nlohmann::json section = nlohmann::json::parse(
      R"({"mode": "sync", "latency.fixed_ms": 2.0, "a": {"b.c": {"d": 1}, "e": 2}, "f.g": {"h.i": 3}})");
  for (const std::string& key : core::leaf_keys(section)) {
    SCOPED_TRACE(key);
    ASSERT_NE(core::find_dotted(section, key), nullptr);
  }
  EXPECT_EQ(*core::find_dotted(section, "a.b.c.d"), 1);
  EXPECT_EQ(*core::find_dotted(section, "f.g.h.i"), 3);
  EXPECT_EQ(core::find_dotted(section, "a.b"), nullptr);
  EXPECT_EQ(core::find_dotted(section, "latency"), nullptr);
}

TEST(RunConfig, ARefusalQuotesAValueThatIsNotUtf8WithoutThrowingItself) {
  // Readers other than the YAML one may hand such a string to a schema.
  const nlohmann::json config = {{"box", {{"world", {{"dt", "1.0 \xae"}}}}}};
  try {
    resolve_run_config(config);
    FAIL() << "accepted";
  } catch (const ConfigError& error) {
    EXPECT_STREQ(error.what(), "box.world.dt: must be a number (got \"1.0 \xef\xbf\xbd\")");
  }
}

TEST(ConfigTree, JsonDocumentsRefuseDuplicateKeysNamingThePath) {
  auto said = [](const std::string& text) -> std::string {
    try {
      parse_json_document(text, "doc");
    } catch (const ConfigError& error) {
      return error.what();
    }
    return "accepted";
  };
  EXPECT_EQ(said(R"({"a": 1, "a": 1})"), "a: duplicate key");
  EXPECT_EQ(said(R"({"o": {"x": 1, "y": 2, "x": 3}})"), "o.x: duplicate key");
  EXPECT_EQ(said(R"({"rows": [{"x": 1}, [0, 1], {"x": 1, "x": 2}]})"), "rows[2].x: duplicate key");
  EXPECT_EQ(said(R"({"a": {"x": 1}, "b": {"x": 1}, "c": [{"x": 1}, {"x": 1}]})"), "accepted");
  EXPECT_EQ(said(R"({"a": 1,})").rfind("doc: malformed JSON: ", 0), 0u);
  EXPECT_EQ(parse_json_document(R"({"m": [[1, 2], [3]], "s": "t"})", "doc"),
            json::parse(R"({"m": [[1, 2], [3]], "s": "t"})"));
}

}  // namespace
}  // namespace hipbot::experiments
