#include "experiments/sweep.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/utsname.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <limits>
#include <set>
#include <sstream>
#include <thread>

#include "experiments/build_info.h"
#include "experiments/config_tree.h"
#include "solvers/solver_registry.h"

namespace hipbot::experiments {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

std::string flatten(const json& params, const std::string& prefix = "") {
  std::string out;
  for (const auto& [key, value] : params.items()) {
    const std::string name = prefix.empty() ? key : prefix + "." + key;
    const std::string part = value.is_object() ? flatten(value, name)
                                               : name + "=" + (value.is_string() ? value.get<std::string>() : value.dump());
    out += (out.empty() ? "" : " ") + part;
  }
  return out;
}

std::string read_text(const std::string& path, const std::string& field) {
  std::ifstream in(path);
  if (!in) throw ConfigError(field + ": cannot read '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw ConfigError("out: cannot write '" + path.string() + "'");
}

std::string machine_description() {
  json m;
  utsname u{};
  if (uname(&u) == 0) m["uname"] = std::string(u.sysname) + " " + u.release + " " + u.machine;
  m["cores"] = std::thread::hardware_concurrency();
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    if (line.rfind("model name", 0) == 0) {
      m["cpu"] = line.substr(line.find(':') + 2);
      break;
    }
  }
  return m.dump();
}

// One finished row: a whole line with one write(2) on an O_APPEND descriptor.
void append_row(int fd, const json& row) {
  const std::string line = row.dump() + "\n";
  size_t written = 0;
  while (written < line.size()) {
    const ssize_t n = ::write(fd, line.data() + written, line.size() - written);
    if (n < 0) throw std::runtime_error(std::string("results: write failed: ") + std::strerror(errno));
    written += static_cast<size_t>(n);
  }
}

json episode_row(const Episode& episode) {
  json row{{"key", episode.key}, {"params", episode.params}};
  try {
    row["metrics"] = run_episode(episode.spec).row;
    row["status"] = "ok";
  } catch (const std::exception& error) {
    row["status"] = "error";
    row["message"] = error.what();
  }
  return row;
}

// More episodes than any sweep on one machine runs; a config beyond it is a typo, and expanding
// it would exhaust memory before the first episode.
constexpr long long kMaxEpisodes = 1'000'000;

Experiment expand_experiment(const json& root, const std::string& yaml_text);

}  // namespace

Experiment load_experiment(const std::string& yaml_text) {
  const json root = parse_yaml_config(yaml_text, "experiment");
  try {
    return expand_experiment(root, yaml_text);
  } catch (const json::exception& error) {
    // Episode keys are JSON: a string that is not UTF-8 cannot be one (found by fuzzing).
    throw ConfigError(std::string("experiment: a value cannot be an episode key: ") + error.what());
  }
}

namespace {

// A whole non-negative integer of the `seeds` mapping.
long long seeds_integer(const json& seeds, const char* key, long long fallback) {
  if (!seeds.contains(key)) return fallback;
  const json& v = seeds.at(key);
  if (!v.is_number_integer() || (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<long long>::max()))) {
    throw ConfigError(std::string("seeds.") + key + ": must be an integer");
  }
  return v.get<long long>();
}

Experiment expand_experiment(const json& r, const std::string& yaml_text) {
  if (!r.is_object()) throw ConfigError("experiment: must be a mapping");
  for (const auto& [key, value] : r.items()) {
    if (key != "name" && key != "base" && key != "variants" && key != "grid" && key != "seeds") {
      throw ConfigError(key + ": unknown key (known: base, grid, name, seeds, variants)");
    }
  }
  Experiment experiment;
  experiment.config_text = yaml_text;
  if (r.contains("name") && !r.at("name").is_string()) throw ConfigError("name: must be a string");
  experiment.name = r.value("name", std::string("experiment"));
  const json base = r.contains("base") ? r.at("base") : json::object();
  if (!base.is_object()) throw ConfigError("base: must be a mapping of run-config keys");
  if (base.contains("seed")) throw ConfigError("base.seed: seeds come from seeds: {first, count}");
  std::vector<json> variants{json::object()};
  if (r.contains("variants")) {
    const json& list = r.at("variants");
    if (!list.is_array() || list.empty()) throw ConfigError("variants: must be a non-empty list of run-config mappings");
    variants.clear();
    for (const json& v : list) {
      if (!v.is_object()) throw ConfigError("variants: every entry must be a mapping");
      if (v.contains("seed")) {
        throw ConfigError("variants[" + std::to_string(variants.size()) + "].seed: seeds come from seeds: {first, count}");
      }
      variants.push_back(v);
    }
  }
  std::vector<json> points{json::object()};
  if (r.contains("grid")) {
    if (!r.at("grid").is_object()) throw ConfigError("grid: must map dotted run-config keys to lists");
    for (const auto& [key, values] : r.at("grid").items()) {
      if (key == "seed") throw ConfigError("grid.seed: seeds come from seeds: {first, count}, not the grid");
      if (!values.is_array() || values.empty()) throw ConfigError("grid." + key + ": must be a non-empty list of values");
      if (static_cast<long long>(points.size()) * static_cast<long long>(values.size()) *
              static_cast<long long>(variants.size()) > kMaxEpisodes) {
        throw ConfigError("grid." + key + ": the experiment would have more than " +
                          std::to_string(kMaxEpisodes) + " episodes");
      }
      std::vector<json> expanded;
      for (const json& point : points) {
        for (const json& value : values) {
          json next = point;
          blending::set_dotted(next, key, value);
          expanded.push_back(next);
        }
      }
      points = std::move(expanded);
    }
  }
  long long first_seed = 0, seed_count = 1;
  if (r.contains("seeds")) {
    const json& seeds = r.at("seeds");
    if (!seeds.is_object()) throw ConfigError("seeds: must be {first: N, count: N}");
    for (const auto& [key, value] : seeds.items()) {
      if (key != "first" && key != "count") throw ConfigError("seeds." + key + ": unknown key (known: count, first)");
    }
    first_seed = seeds_integer(seeds, "first", 0);
    seed_count = seeds_integer(seeds, "count", 1);
    if (seed_count < 1) throw ConfigError("seeds.count: must be an integer >= 1");
    if (first_seed < 0) throw ConfigError("seeds.first: must be >= 0");
    if (seed_count > kMaxEpisodes / static_cast<long long>(variants.size() * points.size())) {
      throw ConfigError("seeds.count: the experiment would have more than " +
                        std::to_string(kMaxEpisodes) + " episodes");
    }
    if (first_seed > std::numeric_limits<long long>::max() - seed_count) {
      throw ConfigError("seeds.first: first + count overflows");
    }
  }
  // `base` may hold the sections of several worlds and blenders (one per world of an env grid):
  // a cell gets those of its own world and blender; a base section no cell uses is refused.
  std::set<std::string> base_sections_used;
  auto is_section = [](const std::string& key) {
    return blending::WorldRegistry::instance().find(key) != nullptr ||
           blending::BlenderRegistry::instance().find(key) != nullptr;
  };
  for (size_t v = 0; v < variants.size(); ++v) {
    for (const json& point : points) {
      for (long long seed = first_seed; seed < first_seed + seed_count; ++seed) {
        Episode episode;
        episode.params = variants[v];
        episode.params.merge_patch(point);
        episode.params["seed"] = seed;
        json full = base;
        full.merge_patch(episode.params);
        const std::string env = full.value("env", RunSpec{}.env), method = full.value("method", RunSpec{}.method);
        for (const auto& [key, value] : base.items()) {
          if (!is_section(key)) continue;
          if (key == env || key == method) {
            base_sections_used.insert(key);
          } else if (!episode.params.contains(key)) {
            full.erase(key);
          }
        }
        try {
          episode.spec = resolve_run_config(full);
        } catch (const ConfigError& error) {
          throw ConfigError(std::string(error.what()) + " (variants[" + std::to_string(v) + "]" +
                            (point.empty() ? std::string() : ", " + flatten(point)) + ")");
        }
        episode.key = episode.params.dump();
        experiment.episodes.push_back(std::move(episode));
      }
    }
  }
  for (const auto& [key, value] : base.items()) {
    if (is_section(key) && base_sections_used.count(key) == 0) {
      throw ConfigError("base." + key + ": no episode of the experiment uses the section " + key);
    }
  }
  return experiment;
}

}  // namespace

Experiment load_experiment_file(const std::string& path) {
  return load_experiment(read_text(path, "config"));
}

std::vector<json> read_results(const std::string& results_path) {
  std::vector<json> rows;
  std::ifstream in(results_path, std::ios::binary);
  if (!in) return rows;
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  size_t start = 0;
  while (start < text.size()) {
    const size_t end = text.find('\n', start);
    if (end == std::string::npos) break;  // a torn last line: dropped
    try {
      rows.push_back(json::parse(text.substr(start, end - start)));
    } catch (const json::exception&) {
      // Only whole lines are ever written; a line that does not parse is not ours.
      throw ConfigError("results: line " + std::to_string(rows.size() + 1) + " of '" + results_path +
                        "' is not a JSON row");
    }
    start = end + 1;
  }
  return rows;
}

int run_sweep(const Experiment& experiment, const std::string& out_dir, const SweepOptions& options) {
  const fs::path dir(out_dir);
  fs::create_directories(dir);
  const fs::path config_path = dir / "config.yaml";
  if (fs::exists(config_path)) {
    if (read_text(config_path.string(), "out") != experiment.config_text) {
      throw ConfigError("out: '" + out_dir + "' holds the results of another experiment config");
    }
  } else {
    write_text(config_path, experiment.config_text);
  }
  write_text(dir / "meta.json",
             json{{"git_commit", build_commit()},
                  {"hipbot_version", build_version()},
                  {"machine", json::parse(machine_description())},
                  {"experiment", experiment.name},
                  {"episodes", experiment.episodes.size()}}
                 .dump(2) + "\n");

  // Resume: keep whole rows, drop a torn tail, skip finished keys.
  const fs::path results_path = dir / "results.jsonl";
  const std::vector<json> existing = read_results(results_path.string());
  if (fs::exists(results_path)) {
    std::uintmax_t whole = 0;
    for (const json& row : existing) whole += row.dump().size() + 1;
    if (fs::file_size(results_path) != whole) fs::resize_file(results_path, whole);
  }
  std::set<std::string> done;
  for (const json& row : existing) done.insert(row.at("key").get<std::string>());
  std::vector<const Episode*> todo;
  for (size_t k = 0; k < experiment.episodes.size(); ++k) {
    if (static_cast<int>(k % options.shard_count) != options.shard_index - 1) continue;
    if (done.count(experiment.episodes[k].key) == 0) todo.push_back(&experiment.episodes[k]);
  }

  const int fd = ::open(results_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd < 0) throw ConfigError("out: cannot open '" + results_path.string() + "'");
  struct Worker {
    pid_t pid;
    int pipe_fd;
    const Episode* episode;
    std::string output;
  };
  std::vector<Worker> workers;
  size_t next = 0, finished = 0;
  const auto start = std::chrono::steady_clock::now();
  // A bar redrawn in place on a terminal; elsewhere (logs, CI) a line every 10 s and at the end.
  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  double last_line = -1e9;
  auto progress = [&] {
    if (!options.progress) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!terminal && finished != todo.size() && elapsed - last_line < 10.0) return;
    last_line = elapsed;
    const double rate = elapsed > 0 ? finished / elapsed : 0.0;
    const double left = rate > 0 ? (todo.size() - finished) / rate : 0.0;
    std::fprintf(stderr, "%s  %zu/%zu episodes, %.1f per s, %.0f s left   %s", terminal ? "\r" : "",
                 finished, todo.size(), rate, left, terminal && finished != todo.size() ? "" : "\n");
  };
  progress();
  while (finished < todo.size()) {
    while (next < todo.size() && static_cast<int>(workers.size()) < options.jobs) {
      int fds[2];
      if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
      std::cout.flush();
      std::cerr.flush();
      const pid_t pid = ::fork();
      if (pid < 0) throw std::runtime_error("fork failed");
      if (pid == 0) {  // the worker: one episode, its row on the pipe
        ::close(fds[0]);
        const std::string line = episode_row(*todo[next]).dump();
        size_t written = 0;
        while (written < line.size()) {
          const ssize_t n = ::write(fds[1], line.data() + written, line.size() - written);
          if (n <= 0) ::_exit(3);
          written += static_cast<size_t>(n);
        }
        ::_exit(0);
      }
      ::close(fds[1]);
      workers.push_back({pid, fds[0], todo[next], {}});
      ++next;
    }
    std::vector<pollfd> polls;
    for (const Worker& w : workers) polls.push_back({w.pipe_fd, POLLIN, 0});
    ::poll(polls.data(), polls.size(), -1);
    for (size_t k = 0; k < workers.size();) {
      Worker& w = workers[k];
      if (polls[k].revents == 0) {
        ++k;
        continue;
      }
      char buffer[65536];
      const ssize_t n = ::read(w.pipe_fd, buffer, sizeof buffer);
      if (n > 0) {
        w.output.append(buffer, static_cast<size_t>(n));
        ++k;
        continue;
      }
      ::close(w.pipe_fd);
      int status = 0;
      ::waitpid(w.pid, &status, 0);
      json row;
      bool parsed = false;
      if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
        try {
          row = json::parse(w.output);
          parsed = true;
        } catch (const json::exception&) {
        }
      }
      if (!parsed) {  // a crashed episode is a row too; the sweep goes on
        row = json{{"key", w.episode->key}, {"params", w.episode->params}, {"status", "error"}};
        row["message"] = WIFSIGNALED(status)
                             ? "worker killed by signal " + std::to_string(WTERMSIG(status))
                             : "worker exited with code " + std::to_string(WEXITSTATUS(status));
      }
      append_row(fd, row);
      ++finished;
      progress();
      polls.erase(polls.begin() + static_cast<long>(k));
      workers.erase(workers.begin() + static_cast<long>(k));
    }
  }
  ::close(fd);
  return static_cast<int>(todo.size());
}

void merge_sweeps(const std::vector<std::string>& shard_dirs, const std::string& out_dir) {
  if (shard_dirs.empty()) throw ConfigError("merge: no shard folders given");
  const std::string config = read_text((fs::path(shard_dirs[0]) / "config.yaml").string(), "merge");
  std::set<std::string> keys;
  std::vector<json> rows;
  for (const std::string& shard : shard_dirs) {
    if (read_text((fs::path(shard) / "config.yaml").string(), "merge") != config) {
      throw ConfigError("merge: '" + shard + "' holds another experiment config than '" + shard_dirs[0] + "'");
    }
    for (const json& row : read_results((fs::path(shard) / "results.jsonl").string())) {
      if (keys.insert(row.at("key").get<std::string>()).second) rows.push_back(row);
    }
  }
  fs::create_directories(out_dir);
  write_text(fs::path(out_dir) / "config.yaml", config);
  if (fs::exists(fs::path(shard_dirs[0]) / "meta.json")) {
    fs::copy_file(fs::path(shard_dirs[0]) / "meta.json", fs::path(out_dir) / "meta.json",
                  fs::copy_options::overwrite_existing);
  }
  std::string text;
  for (const json& row : rows) text += row.dump() + "\n";
  write_text(fs::path(out_dir) / "results.jsonl", text);
}

std::string report_markdown(const std::vector<json>& rows) {
  struct Group {
    std::string label;
    int episodes = 0, failed = 0, success = 0, safe = 0;
    std::string unit;  // the world's length unit
    std::vector<double> d2g, steps, hz;
  };
  std::map<std::string, Group> groups;
  std::vector<std::string> order;
  for (const json& row : rows) {
    json params = row.at("params");
    params.erase("seed");
    const std::string id = params.dump();
    if (groups.count(id) == 0) {
      order.push_back(id);
      groups[id].label = flatten(params);
    }
    Group& g = groups[id];
    ++g.episodes;
    if (row.value("status", "") != "ok") {
      ++g.failed;
      continue;
    }
    const json& m = row.at("metrics");
    g.success += m.at("success").get<bool>();
    g.safe += m.at("safe").get<bool>();
    g.d2g.push_back(m.at("d2g").get<double>());
    if (const blending::World* world = blending::WorldRegistry::instance().find(m.value("env", ""))) {
      g.unit = world->info().length_unit;
    }
    g.steps.push_back(m.at("steps").get<double>());
    // A fixed blend never plans: rows of older versions gave it a "rate" of the loop alone.
    const blending::BlenderType* blender = blending::BlenderRegistry::instance().find(m.value("method", ""));
    const bool plans = blender == nullptr || blender->info().plans;
    if (plans && m.contains("planning_hz") && m.at("planning_hz").is_number() && m.at("planning_hz").get<double>() > 0) {
      g.hz.push_back(m.at("planning_hz").get<double>());
    }
  }
  auto mean_std = [](const std::vector<double>& x, const std::string& format = "%.1f +- %.1f") {
    if (x.empty()) return std::string("-");
    double mean = 0.0;
    for (double v : x) mean += v;
    mean /= x.size();
    double var = 0.0;
    for (double v : x) var += (v - mean) * (v - mean);
    const double sd = x.size() > 1 ? std::sqrt(var / (x.size() - 1)) : 0.0;
    char text[64];
    std::snprintf(text, sizeof text, format.c_str(), mean, sd);
    return std::string(text);
  };
  std::ostringstream out;
  out << "| parameters | episodes | SUC [%] | SAFE [%] | D2G | TS [steps] | planning [Hz] | failed |\n"
      << "|---|---|---|---|---|---|---|---|\n";
  for (const std::string& id : order) {
    const Group& g = groups.at(id);
    const int ok = g.episodes - g.failed;
    char suc[16] = "-", safe[16] = "-", hz[32] = "-";
    if (ok > 0) {
      std::snprintf(suc, sizeof suc, "%.0f", 100.0 * g.success / ok);
      std::snprintf(safe, sizeof safe, "%.0f", 100.0 * g.safe / ok);
    }
    if (!g.hz.empty()) {
      double mean = 0.0;
      for (double v : g.hz) mean += v;
      std::snprintf(hz, sizeof hz, "%.0f", mean / g.hz.size());
    }
    out << "| " << g.label << " | " << g.episodes << " | " << suc << " | " << safe << " | "
        << mean_std(g.d2g, (g.unit == "m" ? "%.3f +- %.3f " : "%.1f +- %.1f ") + g.unit) << " | " << mean_std(g.steps) << " | " << hz << " | " << g.failed << " |\n";
  }
  out << "\nSUC and SAFE over the episodes that ran; D2G and TS: mean +- sample standard deviation; "
         "planning: mean rate over episodes that planned.\n";
  return out.str();
}

}  // namespace hipbot::experiments
