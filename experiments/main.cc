// hipbot: the command-line tool.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <limits>
#include <iostream>
#include <nlohmann/json.hpp>

#include "experiments/agreement.h"
#include "experiments/build_info.h"
#include "experiments/config_tree.h"
#include "experiments/run_spec.h"
#include "experiments/sweep.h"
#include "experiments/solve_json.h"
#include "experiments/solver_comparison.h"
#include "solvers/solver_registry.h"

namespace {

using hipbot::solvers::SolverRegistry;

int list_solvers(bool as_json) {
  nlohmann::json listing = nlohmann::json::array();
  for (const auto& entry : SolverRegistry::instance().entries()) {
    nlohmann::json item{{"name", entry.name}, {"available", entry.solver != nullptr}};
    if (entry.solver == nullptr) {
      item["reason"] = entry.unavailable_reason;
    } else {
      const auto& caps = entry.solver->capabilities();
      item["summary"] = caps.summary;
      nlohmann::json classes = nlohmann::json::array();
      for (auto c : caps.problem_classes) classes.push_back(std::string(to_string(c)));
      item["problems"] = classes;
      item["max_entries"] = caps.max_entries;
      item["interruptible"] = caps.interruptible;
      item["warm_start"] = caps.uses_warm_start;
      item["approximate"] = caps.approximate;
      item["may_stall_within"] = caps.may_stall_within;
      nlohmann::json options = nlohmann::json::array();
      for (const auto& spec : caps.options) {
        options.push_back({{"name", spec.name}, {"default", spec.default_value},
                           {"meaning", spec.meaning}});
      }
      item["options"] = options;
    }
    listing.push_back(item);
  }
  if (as_json) {
    std::cout << listing.dump() << '\n';
    return 0;
  }
  for (const auto& item : listing) {
    std::cout << item["name"].get<std::string>() << ": ";
    if (!item["available"].get<bool>()) {
      std::cout << "NOT AVAILABLE (" << item["reason"].get<std::string>() << ")\n";
      continue;
    }
    std::cout << item["summary"].get<std::string>() << "\n  problems:";
    for (const auto& c : item["problems"]) std::cout << ' ' << c.get<std::string>() << ';';
    const auto max_entries = item["max_entries"].get<long long>();
    std::cout << "\n  max entries: "
              << (max_entries == std::numeric_limits<long long>::max() ? std::string("no limit")
                                                                         : std::to_string(max_entries))
              << ", time limit: "
              << (item["interruptible"].get<bool>() ? "honoured during the solve"
                                                    : "checked before the start only (cannot be interrupted)")
              << ", warm start: " << (item["warm_start"].get<bool>() ? "yes" : "no")
              << (item["approximate"].get<bool>()
                      ? "\n  approximate: converged means the search settled, not optimality"
                      : "")
              << (item["may_stall_within"].get<double>() > 1.0
                      ? "\n  may end stalled with the residual within " +
                            std::to_string(static_cast<int>(item["may_stall_within"].get<double>())) +
                            "x tol (line searches out of precision)"
                      : std::string())
              << '\n';
    for (const auto& o : item["options"]) {
      std::cout << "  option " << o["name"].get<std::string>() << " (default "
                << o["default"].get<std::string>() << "): " << o["meaning"].get<std::string>()
                << '\n';
    }
  }
  return 0;
}

nlohmann::json keys_json(const hipbot::blending::SectionSchema& schema) {
  nlohmann::json keys = nlohmann::json::array();
  for (const auto& k : schema.keys()) {
    keys.push_back({{"name", k.name}, {"type", k.type}, {"range", k.range}, {"meaning", k.meaning},
                    {"default", k.default_value}});
  }
  return keys;
}

void print_keys(const nlohmann::json& keys, const std::string& section) {
  for (const auto& k : keys) {
    std::cout << "  " << section << "." << k["name"].get<std::string>() << " = " << k["default"].dump() << "  "
              << k["range"].get<std::string>() << ": " << k["meaning"].get<std::string>() << '\n';
  }
}

int list_worlds(bool as_json) {
  nlohmann::json listing = nlohmann::json::array();
  for (const auto* world : hipbot::blending::WorldRegistry::instance().entries()) {
    const auto& info = world->info();
    listing.push_back({{"name", info.name}, {"summary", info.summary}, {"length_unit", info.length_unit},
                       {"agents", info.agents}, {"config_section", info.name},
                       {"trajectory_columns", info.trajectory_columns}, {"keys", keys_json(world->config())}});
  }
  if (as_json) {
    std::cout << listing.dump() << '\n';
    return 0;
  }
  for (const auto& w : listing) {
    std::cout << w["name"].get<std::string>() << ": " << w["summary"].get<std::string>() << "\n  unit "
              << w["length_unit"].get<std::string>() << ", " << w["agents"] << " agent(s), section "
              << w["config_section"].get<std::string>() << ", trajectory columns";
    for (const auto& c : w["trajectory_columns"]) std::cout << ' ' << c.get<std::string>();
    std::cout << '\n';
    print_keys(w["keys"], w["name"].get<std::string>());
  }
  return 0;
}

int list_blenders(bool as_json) {
  nlohmann::json listing = nlohmann::json::array();
  for (const auto* blender : hipbot::blending::BlenderRegistry::instance().entries()) {
    const auto& info = blender->info();
    nlohmann::json item{{"name", info.name}, {"summary", info.summary}, {"plans", info.plans},
                        {"uses_solver", info.uses_solver}, {"config_section", info.name},
                        {"keys", keys_json(blender->options())}};
    if (auto problem_class = blender->problem_class(nlohmann::json::object())) {
      item["problem_class"] = std::string(to_string(*problem_class));
    }
    listing.push_back(item);
  }
  if (as_json) {
    std::cout << listing.dump() << '\n';
    return 0;
  }
  for (const auto& b : listing) {
    std::cout << b["name"].get<std::string>() << ": " << b["summary"].get<std::string>() << "\n  "
              << (b["plans"].get<bool>() ? "plans" : "does not plan");
    if (b.contains("problem_class")) {
      std::cout << ", poses " << b["problem_class"].get<std::string>() << " problems to its solver";
    }
    std::cout << '\n';
    print_keys(b["keys"], b["name"].get<std::string>());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hipbot: hierarchical policy blending as optimal transport"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "hipbot " + hipbot::experiments::build_version() + " (commit " +
                                        hipbot::experiments::build_commit() + ")");

  std::string solve_file = "-";
  auto* solve = app.add_subcommand("solve", "Solve one OT problem given as JSON (README.md)");
  solve->add_option("file", solve_file, "problem file, or - for standard input");
  int repeat = 1;
  solve->add_option("--repeat", repeat, "solve N times; time_s is the fastest")
      ->check(CLI::Range(1, 1000000));

  bool solvers_json = false;
  auto* list = app.add_subcommand("solvers", "List the registered solvers");
  list->add_flag("--json", solvers_json, "one JSON array on one line");

  std::uint64_t seed = 7;
  auto* compare = app.add_subcommand("compare", "Every solver on a fixed set of seeded problems");
  compare->add_option("--seed", seed, "seed of the random problems");

  // `run`: a config file, then --set key=value in order, then the aliases; one tree, read once.
  std::string config_file;
  std::vector<std::string> sets;
  bool run_json = false;
  std::string trajectory_csv, record_costs_jsonl;
  auto* run = app.add_subcommand("run", "One episode in a registered world (hipbot worlds)");
  run->add_option("--config", config_file, "YAML run config (hipbot config --defaults lists every key)");
  run->add_option("--set", sets, "key=value for any dotted key of the run config (repeatable)");
  // Aliases of common keys; {env} is the run's world.
  struct Alias {
    const char* flag;
    const char* key;
    const char* help;
    bool is_flag = false;
    const char* also_sets = nullptr;  // "key=value" that the alias sets as well
    std::string value = {};
  };
  std::vector<Alias> aliases{
      {"--env", "env", "the world"},
      {"--method", "method", "the blender"},
      {"--solver", "{method}.solver", "the blender's OT solver (blenders that use one)"},
      {"--seed", "seed", "world, noise and sampler seed"},
      {"--horizon", "rollout.horizon", "rollout steps"},
      {"--mode", "episode.mode", "sync, async-sim or async-real"},
      {"--replan-every", "episode.replan_every", "steps between plans"},
      {"--real-time-factor", "episode.real_time_factor", "async-real: world speed over real time"},
      {"--latency-ms", "episode.latency.fixed_ms", "async-sim: a fixed planning latency", false,
       "episode.latency.model=fixed"},
      {"--planner-time-limit-ms", "planner_time_limit_ms", "wall-time budget of each plan"},
      {"--dynamic", "{env}.dynamic", "moving obstacles (worlds that have them)", true},
      {"--obstacles", "{env}.obstacles", "number of obstacles (worlds that have the key)"},
      {"--obstacle-speed", "{env}.obstacle_speed", "obstacle speed in the world's length unit per s"},
      {"--obstacle-accel", "{env}.obstacle_accel", "Brownian obstacle acceleration (maze)"},
      {"--curl-gain", "{env}.experts.curl.gain", "the curl experts' gain"},
      {"--threads", "{env}.cost.threads", "rollout threads (planar worlds)"},
  };
  for (Alias& alias : aliases) {
    const std::string help = std::string(alias.help) + " (= --set " + alias.key +
                             (alias.also_sets ? std::string(" and ") + alias.also_sets : std::string()) + ")";
    if (alias.is_flag) {
      run->add_flag_callback(alias.flag, [&alias] { alias.value = "true"; }, help);
    } else {
      run->add_option(alias.flag, alias.value, help);
    }
  }
  run->add_option("--trajectory", trajectory_csv, "write the trajectory as CSV (columns: hipbot worlds)");
  run->add_flag("--json", run_json, "metrics as one JSON line");
  run->add_option("--record-costs", record_costs_jsonl,
                  "write every plan's OT problem as a hipbot-solve JSON line (for agree)");

  bool worlds_json = false, blenders_json = false, defaults = false;
  auto* worlds = app.add_subcommand("worlds", "List the registered worlds");
  worlds->add_flag("--json", worlds_json, "one JSON array on one line");
  auto* blenders = app.add_subcommand("blenders", "List the registered blenders");
  blenders->add_flag("--json", blenders_json, "one JSON array on one line");
  auto* config = app.add_subcommand("config", "The run-config schema");
  config->add_flag("--defaults", defaults, "print every key at its default (YAML)")->required();

  std::string experiment_file, experiment_out, shard = "1/1";
  int jobs = 1;
  auto* experiment = app.add_subcommand("experiment", "Run an experiment sweep (README)");
  experiment->add_option("config", experiment_file, "experiment YAML")->required();
  experiment->add_option("--out", experiment_out, "output folder (resumes what it holds)")->required();
  experiment->add_option("--jobs", jobs, "worker processes")->check(CLI::Range(1, 256));
  experiment->add_option("--shard", shard, "i/N: run the i-th of N disjoint slices");
  bool validate_only = false;
  experiment->add_flag("--validate-only", validate_only, "check the file and count its episodes, run none");

  std::string agree_file;
  std::vector<std::string> agree_solvers;
  auto* agree = app.add_subcommand("agree", "Solve recorded OT problems with every solver; compare");
  agree->add_option("file", agree_file, "JSON lines from hipbot run --record-costs (or -)")->required();
  agree->add_option("--solvers", agree_solvers, "only these solvers (default: all available)")
      ->delimiter(',');

  std::string report_dir;
  auto* report = app.add_subcommand("report", "Tables of an experiment folder (writes DIR/report.md)");
  report->add_option("dir", report_dir, "experiment output folder")->required();

  std::string merge_out;
  std::vector<std::string> merge_dirs;
  auto* merge = app.add_subcommand("merge", "Join the shard folders of one experiment");
  merge->add_option("--out", merge_out, "merged folder")->required();
  merge->add_option("dirs", merge_dirs, "shard folders")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    // Help and version exit 0; every usage error is invalid input: exit code 2.
    return app.exit(error) == 0 ? 0 : 2;
  }

  if (*run) {
    using hipbot::experiments::ConfigError;
    hipbot::experiments::RunSpec spec;
    try {
      nlohmann::json tree = config_file.empty() ? nlohmann::json::object()
                                                : hipbot::experiments::read_yaml_config_file(config_file, "config");
      auto resolve_placeholders = [&tree](std::string key) {
        for (const char* name : {"env", "method"}) {
          const std::string placeholder = std::string("{") + name + "}";
          const size_t at = key.find(placeholder);
          if (at == std::string::npos) continue;
          const hipbot::experiments::RunSpec unset;
          const std::string value = tree.contains(name) && tree.at(name).is_string()
                                        ? tree.at(name).get<std::string>()
                                        : (std::string(name) == "env" ? unset.env : unset.method);
          key.replace(at, placeholder.size(), value);
        }
        return key;
      };
      auto set_key = [&tree](const std::string& set) {
        const size_t eq = set.find('=');
        if (eq == std::string::npos || eq == 0) throw ConfigError("set: must be key=value (got '" + set + "')");
        hipbot::blending::set_dotted(tree, set.substr(0, eq), hipbot::experiments::parse_yaml_scalar(set.substr(eq + 1)));
      };
      for (const std::string& set : sets) set_key(set);
      for (const Alias& alias : aliases) {  // env and method first: the others may name them
        if (alias.value.empty()) continue;
        set_key(resolve_placeholders(alias.key) + "=" + alias.value);
        if (alias.also_sets != nullptr) set_key(alias.also_sets);
      }
      spec = hipbot::experiments::resolve_run_config(tree);
    } catch (const ConfigError& error) {
      std::cerr << error.what() << '\n';
      return 2;
    }
    spec.trajectory_csv = trajectory_csv;
    spec.record_costs_jsonl = record_costs_jsonl;
    try {
      const auto outcome = hipbot::experiments::run_episode(spec);
      if (const std::string warning = hipbot::experiments::fallback_warning(outcome); !warning.empty()) {
        std::cerr << warning << '\n';
      }
      if (run_json) {
        std::cout << outcome.row.dump() << '\n';
      } else {
        hipbot::experiments::print_outcome(spec, outcome, std::cout);
      }
    } catch (const std::invalid_argument& error) {
      std::cerr << error.what() << '\n';
      return 2;
    } catch (const std::exception& error) {  // e.g. a world that cannot be set up
      std::cerr << "run: " << error.what() << '\n';
      return 1;
    }
    return 0;
  }
  if (*worlds) return list_worlds(worlds_json);
  if (*blenders) return list_blenders(blenders_json);
  if (*config) {
    std::cout << hipbot::experiments::defaults_yaml();
    return 0;
  }

  if (*solve) {
    if (solve_file == "-") {
      return hipbot::experiments::run_solve(std::cin, std::cout, std::cerr, repeat);
    }
    std::ifstream in(solve_file);
    if (!in) {
      std::cerr << "file: cannot open '" << solve_file << "'\n";
      return 2;
    }
    return hipbot::experiments::run_solve(in, std::cout, std::cerr, repeat);
  }
  if (*list) return list_solvers(solvers_json);
  if (*agree) {
    try {
      std::ifstream file(agree_file);
      if (agree_file != "-" && !file) {
        std::cerr << "file: cannot open '" << agree_file << "'\n";
        return 2;
      }
      const auto problems = hipbot::experiments::read_problem_lines(agree_file == "-" ? std::cin : file);
      hipbot::experiments::print_agreement(hipbot::experiments::agree(problems, agree_solvers),
                                           std::cout);
      return 0;
    } catch (const hipbot::experiments::InputError& error) {
      std::cerr << error.what() << '\n';
      return 2;
    }
  }
  try {
    if (*experiment) {
      hipbot::experiments::SweepOptions options;
      options.jobs = jobs;
      int consumed = 0;  // the whole text must be i/N: "1/3abc" is refused
      if (std::sscanf(shard.c_str(), "%d/%d%n", &options.shard_index, &options.shard_count, &consumed) != 2 ||
          consumed != static_cast<int>(shard.size()) ||
          options.shard_count < 1 || options.shard_index < 1 || options.shard_index > options.shard_count) {
        std::cerr << "shard: must be i/N with 1 <= i <= N (got '" << shard << "')\n";
        return 2;
      }
      const auto sweep = hipbot::experiments::load_experiment_file(experiment_file);
      if (validate_only) {
        std::cout << experiment_file << ": valid, " << sweep.episodes.size() << " episodes\n";
        return 0;
      }
      const int ran = hipbot::experiments::run_sweep(sweep, experiment_out, options);
      std::cerr << sweep.episodes.size() << " episodes in the experiment, " << ran
                << " run now; results in " << experiment_out << "/results.jsonl\n";
      return 0;
    }
    if (*report) {
      const auto rows = hipbot::experiments::read_results(report_dir + "/results.jsonl");
      const std::string table = hipbot::experiments::report_markdown(rows);
      std::ofstream(report_dir + "/report.md") << table;
      std::cout << table;
      return 0;
    }
    if (*merge) {
      hipbot::experiments::merge_sweeps(merge_dirs, merge_out);
      return 0;
    }
  } catch (const hipbot::experiments::ConfigError& error) {
    std::cerr << error.what() << '\n';
    return 2;
  }
  if (*compare) {
    const auto rows = hipbot::experiments::run_comparison(
        hipbot::experiments::default_comparison_cases(seed));
    hipbot::experiments::print_comparison(rows, std::cout);
  }
  return 0;
}
