// hipbot: the command-line tool.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <limits>
#include <iostream>
#include <nlohmann/json.hpp>

#include "experiments/agreement.h"
#include "experiments/episode_run.h"
#include "experiments/run_config.h"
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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hipbot: hierarchical policy blending as optimal transport"};
  app.require_subcommand(1);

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

  hipbot::experiments::RunSpec run_spec;
  // `run --config FILE` sets the defaults that the other options of `run` then override, so the
  // file is read before the command line is parsed.
  std::string config_file;
  for (int k = 1; k + 1 < argc; ++k) {
    if (std::string(argv[k]) == "--config") config_file = argv[k + 1];
  }
  if (!config_file.empty()) {
    try {
      hipbot::experiments::apply_run_config_file(config_file, run_spec);
    } catch (const hipbot::experiments::ConfigError& error) {
      std::cerr << error.what() << '\n';
      return 2;
    }
  }
  bool run_json = false;
  std::string mode(hipbot::blending::to_string(run_spec.episode.mode));
  double latency_ms = -1.0;
  double planner_limit_ms = -1.0;
  int obstacles = -1;
  auto* run = app.add_subcommand("run", "One episode in a planar, the Panda or the MEMA world");
  run->add_option("--env", run_spec.env, "box, maze, panda or mema")
      ->check(CLI::IsMember({"box", "maze", "panda", "mema"}));
  run->add_flag("--dynamic", run_spec.dynamic, "moving obstacles");
  run->add_option("--obstacles", obstacles, "maze, panda: number of obstacles")->check(CLI::Range(0, 200));
  run->add_option("--obstacle-speed", run_spec.obstacle_speed, "px/s when --dynamic")->check(CLI::NonNegativeNumber);
  run->add_option("--obstacle-accel", run_spec.obstacle_accel, "px/s^2 Brownian acceleration (maze)")->check(CLI::NonNegativeNumber);
  run->add_option("--method", run_spec.method, "a registered blender: rmpflow, hipbot, hipbi, nlopt_blackbox");
  run->add_option("--solver", run_spec.solver, "OT solver of hipbot");
  run->add_option("--horizon", run_spec.cost.horizon, "rollout steps")->check(CLI::Range(1, 1000));
  run->add_option("--seed", run_spec.seed, "world and sampler seed");
  run->add_option("--threads", run_spec.cost.threads, "rollout threads")->check(CLI::Range(1, 64));
  run->add_option("--curl-gain", run_spec.experts.curl.gain, "curl experts' gain, u/s^2")
      ->check(CLI::NonNegativeNumber);
  run->add_option("--mode", mode, "sync, async-sim or async-real")
      ->check(CLI::IsMember({"sync", "async-sim", "async-real"}));
  run->add_option("--real-time-factor", run_spec.episode.real_time_factor,
                  "async-real: the world runs this many times faster than real time")
      ->check(CLI::PositiveNumber);
  run->add_option("--latency-ms", latency_ms, "async-sim: fixed planning latency (default: measured)")
      ->check(CLI::NonNegativeNumber);
  run->add_option("--planner-time-limit-ms", planner_limit_ms,
                  "wall-time budget of each plan (every blender; default: none)")
      ->check(CLI::PositiveNumber);
  run->add_option("--replan-every", run_spec.episode.replan_every, "steps between plans")->check(CLI::Range(1, 1000));
  run->add_option("--trajectory", run_spec.trajectory_csv, "write the trajectory as CSV");
  run->add_flag("--json", run_json, "metrics as one JSON line");
  run->add_option("--record-costs", run_spec.record_costs_jsonl,
                  "hipbot: write every plan's OT problem as a hipbot-solve JSON line (for agree)");
  run->add_option("--config", config_file, "YAML file with defaults for every option (README)");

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
    run_spec.episode.mode = *hipbot::blending::execution_mode_from_string(mode);
    if (planner_limit_ms > 0.0) run_spec.blender.time_limit_s = planner_limit_ms * 1e-3;
    if (latency_ms >= 0.0) {
      run_spec.episode.latency.kind = hipbot::blending::LatencyModel::Kind::kFixed;
      run_spec.episode.latency.fixed_s = latency_ms * 1e-3;
    }
    if (obstacles >= 0) (run_spec.env == "panda" ? run_spec.panda.obstacles : run_spec.maze.obstacles) = obstacles;
    try {
      const hipbot::blending::EpisodeMetrics metrics = hipbot::experiments::run_spec_episode(run_spec);
      if (run_json) {
        std::cout << hipbot::experiments::metrics_json(run_spec, metrics) << '\n';
      } else {
        hipbot::experiments::print_metrics(run_spec, metrics, std::cout);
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
      if (std::sscanf(shard.c_str(), "%d/%d", &options.shard_index, &options.shard_count) != 2 ||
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
