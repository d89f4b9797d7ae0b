#include "experiments/results_folder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <ostream>
#include <sstream>

#include "blending/blender_registry.h"
#include "core/world.h"
#include "experiments/build_info.h"
#include "experiments/output_files.h"
#include "experiments/paired_statistics.h"
#include "experiments/provenance.h"

namespace hipbot::experiments {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// One line of the report: the episodes of one parameter set (all but the seed).
struct ReportGroup {
  std::string label;
  json params;
  int episodes = 0, failed = 0, success = 0, safe = 0;
  std::string unit;                             // the world's length unit
  std::vector<double> d2g, steps, seconds, hz;  // seconds: steps * the row's dt_s, where recorded
  std::vector<double> hz_median;                // rows made before planning_hz_median have none
};

std::vector<ReportGroup> report_groups(const std::vector<json>& rows) {
  std::map<std::string, size_t> index;
  std::vector<ReportGroup> groups;
  for (const json& row : rows) {
    json params = row.at("params");
    params.erase("seed");
    const std::string id = params.dump();
    if (index.count(id) == 0) {
      index[id] = groups.size();
      groups.push_back({});
      groups.back().label = describe_params(params);
      groups.back().params = params;
    }
    ReportGroup& g = groups[index[id]];
    ++g.episodes;
    if (row.value("status", "") != "ok") {
      ++g.failed;
      continue;
    }
    const json& m = row.at("metrics");
    g.success += m.value("success", false);
    g.safe += m.value("safe", false);
    if (m.contains("d2g") && m.at("d2g").is_number()) g.d2g.push_back(m.at("d2g").get<double>());
    if (const core::World* world = core::WorldRegistry::instance().find(m.value("env", ""))) {
      g.unit = world->info().length_unit;
    }
    if (m.contains("steps") && m.at("steps").is_number()) {
      g.steps.push_back(m.at("steps").get<double>());
      if (m.contains("dt_s") && m.at("dt_s").is_number()) {
        g.seconds.push_back(m.at("steps").get<double>() * m.at("dt_s").get<double>());
      }
    }
    // A fixed blend never plans: rows of older versions gave it a "rate" of the loop alone.
    const blending::BlenderType* blender = blending::BlenderRegistry::instance().find(m.value("method", ""));
    const bool plans = blender == nullptr || blender->info().plans;
    if (plans && m.contains("planning_hz") && m.at("planning_hz").is_number() &&
        m.at("planning_hz").get<double>() > 0) {
      g.hz.push_back(m.at("planning_hz").get<double>());
      if (m.contains("planning_hz_median") && m.at("planning_hz_median").is_number()) {
        g.hz_median.push_back(m.at("planning_hz_median").get<double>());
      }
    }
  }
  return groups;
}

struct MeanStd {
  double mean = std::nan(""), sd = std::nan("");
};
MeanStd mean_std(const std::vector<double>& x) {
  MeanStd r;
  if (x.empty()) return r;
  r.mean = 0.0;
  for (double v : x) r.mean += v;
  r.mean /= static_cast<double>(x.size());
  double var = 0.0;
  for (double v : x) var += (v - r.mean) * (v - r.mean);
  r.sd = x.size() > 1 ? std::sqrt(var / static_cast<double>(x.size() - 1)) : 0.0;
  return r;
}

std::string format_mean_std(const std::vector<double>& x, const char* format) {
  if (x.empty()) return "-";
  const MeanStd s = mean_std(x);
  char text[64];
  std::snprintf(text, sizeof text, format, s.mean, s.sd);
  return text;
}

double percent(int part, int whole) { return whole > 0 ? 100.0 * part / whole : std::nan(""); }

// The 95 % Wilson score interval of a rate of `part` in `whole`, in percent: unlike the normal
// approximation it stays inside [0, 100] and is not empty at 0 or 100 %.
Interval wilson_percent(int part, int whole) {
  const Interval ci = wilson_interval(part, whole);
  return {100.0 * ci.low, 100.0 * ci.high};
}

std::string rate_text(int part, int whole) {
  if (whole <= 0) return "-";
  const Interval ci = wilson_percent(part, whole);
  char text[48];
  std::snprintf(text, sizeof text, "%.0f [%.0f, %.0f]", percent(part, whole), ci.low, ci.high);
  return text;
}

json number_or_null(double x) { return std::isfinite(x) ? json(x) : json(); }

json wilson_json(int part, int whole) {
  const Interval ci = wilson_percent(part, whole);
  return {number_or_null(ci.low), number_or_null(ci.high)};
}

bool complete(const FolderContents& f) { return f.expected > 0 && f.held == f.expected && f.errors == 0; }

std::string commits_text(const FolderContents& f) {
  std::string out;
  for (const std::string& c : f.commits) out += (out.empty() ? "" : ", ") + c;
  return out.empty() ? "none" : out;
}

// The distinct commands of the folder's history, the binary named without its folder (an
// installed copy's path says nothing about the results).
std::string commands_text(const FolderContents& f) {
  std::vector<std::string> commands;
  for (const json& entry : f.meta.value("history", json::array())) {
    std::string line = entry.value("command_line", std::string());
    if (line.empty()) continue;
    const size_t space = line.find(' ');
    const size_t slash = line.rfind('/', space);
    if (slash != std::string::npos) line.erase(0, slash + 1);
    if (std::find(commands.begin(), commands.end(), line) == commands.end()) commands.push_back(line);
  }
  if (commands.empty()) return "commands not recorded";
  std::string out;
  for (const std::string& c : commands) out += (out.empty() ? "`" : "; `") + c + "`";
  return out;
}

}  // namespace

std::string report_markdown(const std::vector<json>& rows) {
  std::ostringstream out;
  out << "| parameters | episodes | SUC [%] | SAFE [%] | D2G | TS [steps] | TS [s] | planning [Hz] | "
         "planning, median [Hz] | failed |\n"
      << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ReportGroup& g : report_groups(rows)) {
    const int ok = g.episodes - g.failed;
    const std::string suc = rate_text(g.success, ok), safe = rate_text(g.safe, ok);
    char hz[32] = "-";
    if (!g.hz.empty()) std::snprintf(hz, sizeof hz, "%.0f", mean_std(g.hz).mean);
    char hz_median[32] = "-";
    if (!g.hz_median.empty()) std::snprintf(hz_median, sizeof hz_median, "%.0f", mean_std(g.hz_median).mean);
    const std::string d2g_format = std::string(g.unit == "m" ? "%.3f +- %.3f " : "%.1f +- %.1f ") + g.unit;
    out << "| " << g.label << " | " << g.episodes << " | " << suc << " | " << safe << " | "
        << format_mean_std(g.d2g, d2g_format.c_str()) << " | " << format_mean_std(g.steps, "%.1f +- %.1f")
        << " | " << format_mean_std(g.seconds, "%.2f +- %.2f") << " | " << hz << " | " << hz_median << " | "
        << g.failed << " |\n";
  }
  out << "\nSUC and SAFE over the episodes that ran, with their 95 % Wilson intervals in brackets; D2G and "
         "TS: "
         "mean +- sample standard deviation (TS in seconds: steps x the world's dt; - for rows made before "
         "dt "
         "was recorded); planning: the episodes' rates (1 / mean latency) averaged over episodes that "
         "planned; median: the same of 1 / median latency, which one slow plan barely moves (- for rows "
         "made before it was recorded).\n";
  return out.str();
}

FolderContents read_folder(const std::string& dir, const std::string& field) {
  const fs::path path(dir);
  std::error_code error;
  if (!fs::is_directory(path, error)) throw ConfigError(field + ": '" + dir + "' is not a folder");
  if (!fs::exists(path / "config.yaml") || !fs::exists(path / "results.jsonl")) {
    throw ConfigError(field + ": '" + dir +
                      "' is not an experiment folder (it needs config.yaml and results.jsonl)");
  }
  FolderContents f;
  f.dir = dir;
  f.meta = read_folder_meta(path, field);
  f.experiment_name = f.meta.value("experiment", std::string());
  if (f.meta.contains("shard") && f.meta.at("shard").is_string()) {
    std::sscanf(f.meta.at("shard").get<std::string>().c_str(), "%d/%d", &f.shard_index, &f.shard_count);
  }
  try {
    // A `plugins:` list is relative to the experiment file's folder, recorded in meta.json.
    const json plugin_dir = f.meta.value("plugin_dir", json(path.string()));
    f.experiment =
        load_experiment_file((path / "config.yaml").string(),
                             plugin_dir.is_string() ? plugin_dir.get<std::string>() : path.string());
    f.experiment_name = f.experiment->name;
  } catch (const ConfigError& e) {
    f.config_error = e.what();
  }
  const ResultsFile file = read_results_file(path / "results.jsonl");
  f.problems = file.problems;
  if (file.partial_tail)
    f.problems.push_back("results.jsonl: the last line is partial (a row being written, or torn)");
  f.rows = rows_by_key(file.rows);
  for (const std::string& key : f.rows.conflicts) {
    f.problems.push_back("results.jsonl: two ok rows of " + key + " disagree; the first is reported");
  }
  for (const json& row : file.rows) f.commits.insert(row_commit(row, f.meta));
  for (const json& entry : f.meta.value("history", json::array())) {
    for (const char* when : {"started", "finished"}) {
      if (!entry.contains(when) || !entry.at(when).is_string()) continue;
      const std::string date = entry.at(when).get<std::string>();
      if (f.first_date.empty() || date < f.first_date) f.first_date = date;
      if (f.last_date.empty() || date > f.last_date) f.last_date = date;
    }
  }
  if (f.experiment) {
    std::set<std::string> keys;
    for (size_t k = 0; k < f.experiment->size(); ++k) {
      if (in_shard(k, f.shard_index, f.shard_count)) keys.insert(f.experiment->key(k));
    }
    f.expected = keys.size();
    for (const json& row : f.rows.rows) {
      if (keys.count(row.at("key").get<std::string>()) == 0) continue;
      ++f.held;
      f.errors += row.at("status") == "error";
    }
    if (f.held < f.rows.rows.size()) {
      f.problems.push_back(std::to_string(f.rows.rows.size() - f.held) +
                           " rows are not episodes of config.yaml's shard " + std::to_string(f.shard_index) +
                           "/" + std::to_string(f.shard_count));
    }
  } else {
    f.held = f.rows.rows.size();
    for (const json& row : f.rows.rows) f.errors += row.at("status") == "error";
  }
  return f;
}

FolderContents merge_sweeps(const std::vector<std::string>& shard_dirs, const std::string& out_dir,
                            std::ostream& notes) {
  if (shard_dirs.empty()) throw ConfigError("merge: no shard folders given");
  const fs::path out(out_dir);
  std::error_code error;
  for (const std::string& shard : shard_dirs) {
    if (fs::exists(out, error) && fs::equivalent(shard, out, error)) {
      throw ConfigError("merge: --out '" + out_dir +
                        "' is one of the shard folders; merge into a new folder");
    }
  }
  const std::string config = read_folder_file(fs::path(shard_dirs[0]) / "config.yaml");
  std::vector<FolderContents> shards;
  for (const std::string& shard : shard_dirs) {
    shards.push_back(read_folder(shard, "merge"));
    if (read_folder_file(fs::path(shard) / "config.yaml") != config) {
      throw ConfigError("merge: '" + shard + "' holds another experiment config than '" + shard_dirs[0] +
                        "'");
    }
    for (const std::string& key : shards.back().rows.conflicts) {
      throw ConfigError("merge: '" + shard + "' holds two ok rows of " + key + " that disagree");
    }
  }
  if (!shards[0].experiment)
    throw ConfigError("merge: config.yaml of '" + shard_dirs[0] + "': " + shards[0].config_error);
  // Shards whose rows were made with other robot files (sweep.cc: meta.json's world_files) are
  // results of another experiment.
  auto hashes = [](const json& meta) {
    std::vector<std::string> sha256s;
    for (const json& file : meta.value("world_files", json::array()))
      sha256s.push_back(file.value("sha256", ""));
    return sha256s;
  };
  for (size_t s = 1; s < shards.size(); ++s) {
    if (hashes(shards[s].meta) != hashes(shards[0].meta)) {
      throw ConfigError("merge: '" + shard_dirs[s] +
                        "' was made with other world files (meta.json's world_files) than '" + shard_dirs[0] +
                        "'");
    }
  }
  const Experiment& experiment = *shards[0].experiment;
  // out_dir: new, empty, or an earlier merge of this experiment (rewritten whole). Its lock is
  // taken before its contents are judged, so that a merge running there is named as such.
  if (fs::exists(out, error) && !fs::is_directory(out, error))
    throw ConfigError("merge: --out '" + out_dir + "' is a file");
  fs::create_directories(out, error);
  if (error) throw OutputError("merge: cannot create '" + out_dir + "': " + error.message());
  FolderLock lock(out, "merge", notes);
  const bool ours = fs::exists(out / "config.yaml") && read_folder_file(out / "config.yaml") == config;
  const auto is_lock_file = [](const fs::path& p) {
    const std::string name = p.filename().string();
    return name == "lock" || name.rfind(".lock.", 0) == 0;
  };
  const bool empty = std::all_of(fs::directory_iterator(out), fs::directory_iterator(),
                                 [&](const fs::directory_entry& e) { return is_lock_file(e.path()); });
  if (!ours && !empty) {
    throw ConfigError("merge: --out '" + out_dir + "' holds " +
                      (fs::exists(out / "config.yaml") ? "another experiment" : "files of no experiment") +
                      "; merge into a new or empty folder");
  }
  // What a shard holds that is not a row (a line of another kind, a torn tail) stays in the
  // shard and is named here, as report and resume name it.
  for (const FolderContents& shard : shards) {
    for (const std::string& problem : shard.problems) {
      notes << "merge: '" << shard.dir << "': " << problem << " (not merged)\n";
    }
  }
  std::map<std::string, json> by_key;
  std::map<std::string, std::string> source;
  for (size_t s = 0; s < shards.size(); ++s) {
    for (const json& row : shards[s].rows.rows) {
      const std::string key = row.at("key").get<std::string>();
      auto [it, fresh] = by_key.emplace(key, row);
      if (fresh) {
        source[key] = shard_dirs[s];
      } else if (it->second.at("status") != "ok") {
        it->second = row;
        source[key] = shard_dirs[s];
      } else if (row.at("status") == "ok" && !same_outcome(it->second, row)) {
        throw ConfigError("merge: " + key + " has conflicting rows in '" + source[key] + "' and '" +
                          shard_dirs[s] + "'");
      }
    }
  }
  std::string text;
  size_t held = 0, errors = 0;
  for (size_t k = 0; k < experiment.size(); ++k) {
    const auto it = by_key.find(experiment.key(k));
    if (it == by_key.end()) continue;
    text += it->second.dump() + "\n";
    ++held;
    errors += it->second.at("status") == "error";
  }
  if (held < by_key.size()) {
    notes << "merge: " << by_key.size() - held
          << " rows of the shards are not episodes of config.yaml; left out\n";
  }
  json meta{{"experiment", experiment.name},
            {"episodes", experiment.size()},
            {"shard", "1/1"},
            {"history", json::array()}};
  for (const char* carried : {"plugin_dir", "world_files"}) {
    if (shards[0].meta.contains(carried)) meta[carried] = shards[0].meta.at(carried);
  }
  for (const FolderContents& shard : shards) {
    for (const json& entry : shard.meta.value("history", json::array())) meta["history"].push_back(entry);
  }
  json entry = invocation_entry();
  entry["merged"] = shard_dirs;
  entry["episodes_held"] = held;
  meta["history"].push_back(entry);
  write_file_atomically(out / "config.yaml", config, "merge");
  write_file_atomically(out / "results.jsonl", text, "merge");
  write_file_atomically(out / "meta.json", meta.dump(2) + "\n", "merge");
  notes << "merged " << held << " of " << experiment.size() << " episodes"
        << (held < experiment.size() ? " (" + std::to_string(experiment.size() - held) + " missing)" : "")
        << (errors > 0 ? ", " + std::to_string(errors) + " of them errors" : "") << " into " << out_dir
        << '\n';
  return read_folder(out_dir, "merge");
}

std::string report_document(const FolderContents& f) {
  std::ostringstream out;
  out << "# " << (f.experiment_name.empty() ? f.dir : f.experiment_name) << "\n\n";
  if (f.expected > 0) {
    out << f.held << " of " << f.expected << " episodes";
    if (f.shard_count > 1) out << " (shard " << f.shard_index << "/" << f.shard_count << ")";
    if (!complete(f)) {
      out << ": INCOMPLETE (" << f.expected - f.held << " missing, " << f.errors << " errors)";
    }
  } else {
    out << f.held
        << " episodes (config.yaml does not load with this binary, so the expected count is unknown: "
        << f.config_error << ")";
  }
  out << "; commits: " << commits_text(f)
      << "; dates: " << (f.first_date.empty() ? std::string("unknown") : f.first_date + " to " + f.last_date)
      << "\n\n";
  out << "Made by " << commands_text(f) << "; this report by `hipbot report " << f.dir << "` (hipbot "
      << build_commit() << ").\n\n";
  for (const std::string& problem : f.problems) out << "- " << problem << '\n';
  if (!f.problems.empty()) out << '\n';
  out << report_markdown(f.rows.rows);
  return out.str();
}

json report_json(const FolderContents& f) {
  json groups = json::array();
  for (const ReportGroup& g : report_groups(f.rows.rows)) {
    const int ok = g.episodes - g.failed;
    const MeanStd d2g = mean_std(g.d2g), steps = mean_std(g.steps), seconds = mean_std(g.seconds),
                  hz = mean_std(g.hz), hz_median = mean_std(g.hz_median);
    groups.push_back({{"parameters", g.params},
                      {"label", g.label},
                      {"episodes", g.episodes},
                      {"failed", g.failed},
                      {"suc_percent", number_or_null(percent(g.success, ok))},
                      {"safe_percent", number_or_null(percent(g.safe, ok))},
                      {"suc_wilson95", wilson_json(g.success, ok)},
                      {"safe_wilson95", wilson_json(g.safe, ok)},
                      {"d2g_mean", number_or_null(d2g.mean)},
                      {"d2g_std", number_or_null(d2g.sd)},
                      {"length_unit", g.unit},
                      {"ts_mean", number_or_null(steps.mean)},
                      {"ts_std", number_or_null(steps.sd)},
                      {"ts_s_mean", number_or_null(seconds.mean)},
                      {"ts_s_std", number_or_null(seconds.sd)},
                      {"planning_hz", number_or_null(hz.mean)},
                      {"planning_hz_median", number_or_null(hz_median.mean)}});
  }
  return {{"experiment", f.experiment_name},
          {"expected", f.expected},
          {"held", f.held},
          {"errors", f.errors},
          {"complete", complete(f)},
          {"commits", f.commits},
          {"first_date", f.first_date},
          {"last_date", f.last_date},
          {"problems", f.problems},
          {"groups", groups}};
}

std::string report_csv(const FolderContents& f) {
  const json report = report_json(f);
  const char* columns[] = {"label",     "episodes", "failed",      "suc_percent",       "safe_percent",
                           "d2g_mean",  "d2g_std",  "length_unit", "ts_mean",           "ts_std",
                           "ts_s_mean", "ts_s_std", "planning_hz", "planning_hz_median"};
  std::ostringstream out;
  for (size_t c = 0; c < std::size(columns); ++c) out << (c ? "," : "") << columns[c];
  out << '\n';
  for (const json& g : report.at("groups")) {
    for (size_t c = 0; c < std::size(columns); ++c) {
      const json& v = g.at(columns[c]);
      out << (c ? "," : "");
      if (v.is_string()) {
        std::string text = v.get<std::string>();
        std::string quoted;
        for (char ch : text) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
        out << '"' << quoted << '"';
      } else if (!v.is_null()) {
        out << v.dump();
      }
    }
    out << '\n';
  }
  return out.str();
}

}  // namespace hipbot::experiments
