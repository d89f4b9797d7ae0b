#pragma once
// Experiment sweeps: a YAML file expands into episodes; `hipbot experiment` runs them in worker
// processes and appends one JSON line per finished episode to DIR/results.jsonl.
//
// Experiment file:
//   name: quick
//   base: {<run config keys>}            applied to every episode (experiments/configs/run_defaults.yaml)
//   variants: [{<run config keys>}, ...] optional; each episode uses one (default: one empty)
//   grid: {<dotted key>: [values], ...}  optional; every combination (e.g. cost.horizon: [5, 10])
//   seeds: {first: 0, count: 10}
// An episode's parameters are the variant, the grid point and the seed merged into one run
// config; its key is their canonical JSON (sorted keys). Every episode's config is validated
// before any runs.
//
// Nothing is lost: each row is written with one append of a whole line; an interrupted run leaves
// at most a torn last line, which the next run drops before resuming; finished keys are skipped.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "experiments/run_spec.h"

namespace hipbot::experiments {

struct Episode {
  std::string key;        // canonical JSON of `params`
  nlohmann::json params;  // the run-config overrides of this episode (seed included)
  RunSpec spec;
};

struct Experiment {
  std::string name;
  std::string config_text;  // the file as given
  std::vector<Episode> episodes;
};

// Throws ConfigError naming the key ("variants[1].cost.horizn: unknown key ...").
Experiment load_experiment(const std::string& yaml_text);
Experiment load_experiment_file(const std::string& path);

struct SweepOptions {
  int jobs = 1;
  int shard_index = 1;  // 1-based
  int shard_count = 1;
  bool progress = true;
};

// Runs the episodes of `experiment` missing from out_dir/results.jsonl. Returns the number of
// episodes run. Throws ConfigError when out_dir holds another experiment.
int run_sweep(const Experiment& experiment, const std::string& out_dir, const SweepOptions& options);

// The rows of a results file, dropping a torn last line.
std::vector<nlohmann::json> read_results(const std::string& results_path);

// Joins shard folders of one experiment into out_dir (refuses different configs).
void merge_sweeps(const std::vector<std::string>& shard_dirs, const std::string& out_dir);

// Markdown table per group of parameters (all but the seed): SUC %, SAFE %, D2G and TS mean +-
// sample std, planning rate, episodes, failed episodes.
std::string report_markdown(const std::vector<nlohmann::json>& rows);

}  // namespace hipbot::experiments
