#include "experiments/claims.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "experiments/config_tree.h"
#include "experiments/paired_comparisons.h"
#include "experiments/results_folder.h"

namespace hipbot::experiments {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

json number_or_null(double x) { return std::isfinite(x) ? json(x) : json(); }

std::string text_field(const json& claim, const std::string& key, const std::string& where, bool required) {
  if (!claim.contains(key)) {
    if (required) throw ConfigError(where + "." + key + ": missing");
    return "";
  }
  const json& v = claim.at(key);
  if (!v.is_string() || v.get<std::string>().empty())
    throw ConfigError(where + "." + key + ": must be a text");
  return v.get<std::string>();
}

std::string format(const char* pattern, double x) {
  if (!std::isfinite(x)) return "-";
  char text[64];
  std::snprintf(text, sizeof text, pattern, x);
  return text;
}

// The paper's numbers of a claim: a text as given, or cells of paper_tables.yaml.
std::string paper_text(const json& paper, const json& tables, const std::string& metric,
                       const std::string& where) {
  if (paper.is_null()) return "not reported";
  if (paper.is_string()) return paper.get<std::string>();
  if (!paper.is_object() || !paper.contains("table")) {
    throw ConfigError(where + ".paper: must be a text or {table, world, cell, baseline}");
  }
  const std::string table = paper.at("table").is_string() ? paper.at("table").get<std::string>() : "";
  if (!tables.is_object() || !tables.contains(table) || !tables.at(table).is_array()) {
    throw ConfigError(where + ".paper.table: '" + table + "' is not a table of paper_tables");
  }
  const std::string world = paper.value("world", std::string());
  auto value_of = [&](const char* side) -> std::string {
    if (!paper.contains(side)) return "";
    const json& want = paper.at(side);
    for (const json& row : tables.at(table)) {
      bool same = want.is_object();
      for (const auto& [key, value] : want.items()) same = same && row.contains(key) && row.at(key) == value;
      if (!same) continue;
      if (!row.contains(world) || !row.at(world).contains(metric)) {
        throw ConfigError(where + ".paper: the row has no " + world + "." + metric);
      }
      const json& v = row.at(world).at(metric);
      return format(metric == "suc" || metric == "safe" ? "%.0f %%" : "%.1f",
                    v.is_array() ? v.at(0).get<double>() : v.get<double>());
    }
    throw ConfigError(where + ".paper." + side + ": no row of " + table + " matches " +
                      core::value_text(want));
  };
  const std::string cell = value_of("cell"), baseline = value_of("baseline");
  return baseline.empty() ? cell : cell + " vs " + baseline;
}

struct Folder {
  FolderContents contents;
  GroupedFolder grouped;
};

const std::set<std::string> kClaimKeys = {"id",       "claim", "source", "experiment", "cell",
                                          "baseline", "level", "metric", "direction",  "paper"};

// The cell groups of a claim and, for each, the one baseline group it pairs with.
std::vector<PairedBlock> paired_blocks(const GroupedFolder& folder, const Selector& baseline,
                                       const std::vector<const EpisodeGroup*>& cells,
                                       const std::string& where) {
  std::set<std::string> named;
  for (const auto& [key, value] : baseline.conditions) named.insert(key);
  std::vector<PairedBlock> blocks;
  for (const EpisodeGroup* c : cells) {
    std::vector<const EpisodeGroup*> matches;
    for (const EpisodeGroup& b : folder.groups) {
      if (&b == c || !baseline.matches(b)) continue;
      bool same_stratum = true;
      for (const std::string& key : folder.grid_keys) {
        if (named.count(key) == 0) same_stratum = same_stratum && b.stratum.at(key) == c->stratum.at(key);
      }
      if (same_stratum) matches.push_back(&b);
    }
    if (matches.size() != 1) {
      throw ConfigError(where + ".baseline: '" + baseline.text + "' matches " +
                        std::to_string(matches.size()) + " groups of '" + folder.dir +
                        "' for the cell group " + c->label +
                        " (one is needed: name the grid keys and variant keys that pick it)");
    }
    blocks.push_back(seed_pairs(*c, *matches[0]));
  }
  return blocks;
}

}  // namespace

ClaimsReport evaluate_claims(const std::string& claims_file, const std::string& results_dir,
                             const BootstrapSettings& settings) {
  const json root = read_yaml_config_file(claims_file, "claims");
  if (!root.is_object() || !root.contains("claims") || !root.at("claims").is_array()) {
    throw ConfigError("claims: the file needs a list `claims:`");
  }
  for (const auto& [key, value] : root.items()) {
    if (key != "claims" && key != "paper_tables") {
      throw ConfigError(key + ": unknown key (known: claims, paper_tables)");
    }
  }
  json tables = json::object();
  if (root.contains("paper_tables")) {
    const fs::path path = fs::path(claims_file).parent_path() / root.at("paper_tables").get<std::string>();
    tables = read_yaml_config_file(path.string(), "paper_tables");
  }
  ClaimsReport report;
  std::map<std::string, Folder> folders;
  std::vector<double> p;
  std::set<std::string> ids;
  const json& claims = root.at("claims");
  for (size_t i = 0; i < claims.size(); ++i) {
    const json& claim = claims[i];
    const std::string where = "claims[" + std::to_string(i) + "]";
    if (!claim.is_object()) throw ConfigError(where + ": must be a mapping");
    for (const auto& [key, value] : claim.items()) {
      if (kClaimKeys.count(key) == 0) throw ConfigError(where + "." + key + ": unknown key");
    }
    const std::string id = text_field(claim, "id", where, true);
    if (!ids.insert(id).second) throw ConfigError(where + ".id: '" + id + "' is used twice");
    const std::string experiment = text_field(claim, "experiment", where, true);
    const std::string metric = text_field(claim, "metric", where, true);
    const std::string direction = text_field(claim, "direction", where, true);
    if (metric != "suc" && metric != "safe" && metric != "d2g" && metric != "ts") {
      throw ConfigError(where + ".metric: '" + metric + "' is not one of suc, safe, d2g, ts");
    }
    if (direction != "higher" && direction != "lower") {
      throw ConfigError(where + ".direction: '" + direction + "' is not higher or lower");
    }
    const bool has_level = claim.contains("level"), has_baseline = claim.contains("baseline");
    if (has_level == has_baseline) throw ConfigError(where + ": give either `baseline` or `level`");
    if (!claim.contains("cell")) throw ConfigError(where + ".cell: missing");
    const Selector cell = selector_from_mapping(claim.at("cell"), where + ".cell");

    if (folders.count(experiment) == 0) {
      const std::string dir = (fs::path(results_dir) / experiment).string();
      Folder folder{read_folder(dir, where + ".experiment"), {}};
      folder.grouped = group_episodes(folder.contents);
      folders.emplace(experiment, std::move(folder));
      report.folders.push_back(dir);
    }
    const GroupedFolder& folder = folders.at(experiment).grouped;
    std::vector<const EpisodeGroup*> cells;
    std::string labels;
    for (const EpisodeGroup& g : folder.groups) {
      if (cell.matches(g)) cells.push_back(&g);
      labels += (labels.empty() ? "" : "; ") + g.label;
    }
    if (cells.empty()) {
      throw ConfigError(where + ".cell: '" + cell.text + "' selects no group of '" + folder.dir +
                        "' (its groups: " + labels + ")");
    }
    const bool rate = metric == "suc" || metric == "safe";
    json entry = {{"id", id},
                  {"claim", text_field(claim, "claim", where, true)},
                  {"source", text_field(claim, "source", where, false)},
                  {"experiment", experiment},
                  {"metric", metric},
                  {"direction", direction},
                  {"cell", cell.text},
                  {"paper", paper_text(claim.value("paper", json()), tables, metric, where)}};
    double effect = kNaN, cell_value = kNaN, reference_value = kNaN, claim_p = kNaN;
    Interval ci = undefined_interval();
    std::optional<long long> seeds;
    long long n = 0;
    std::string unit = rate ? "%" : metric == "ts" ? "steps" : cells.front()->length_unit;
    if (has_level) {
      if (!rate) throw ConfigError(where + ".level: a level claim takes suc or safe");
      if (!claim.at("level").is_number() || !(claim.at("level").get<double>() > 0.0) ||
          !(claim.at("level").get<double>() < 100.0)) {
        throw ConfigError(where + ".level: must be a percentage in (0, 100)");
      }
      const double level = claim.at("level").get<double>();
      long long hits = 0;
      for (const EpisodeGroup* g : cells) {
        for (const auto& [seed, e] : g->episodes) {
          ++n;
          hits += metric == "suc" ? e.success : e.safe;
        }
      }
      if (n > 0) {
        cell_value = 100.0 * static_cast<double>(hits) / static_cast<double>(n);
        effect = cell_value - level;
        const Interval w = wilson_interval(hits, n);
        ci = {100.0 * w.low - level, 100.0 * w.high - level};
        claim_p = binomial_test_p(hits, n, level / 100.0);
        seeds = rate_seeds_needed(cell_value / 100.0, level / 100.0);
      }
      reference_value = level;
      entry["level"] = level;
      entry["baseline"] = nullptr;
      entry["ours"] = format("%.0f %%", cell_value) + " of " + std::to_string(n) +
                      (n == 1 ? " episode (level " : " episodes (level ") + format("%g %%", level) + ")";
    } else {
      const Selector baseline = selector_from_mapping(claim.at("baseline"), where + ".baseline");
      const Comparison c = compare_paired(paired_blocks(folder, baseline, cells, where), settings);
      n = c.pairs;
      const PairedMetric& m = metric == "suc"    ? c.suc
                              : metric == "safe" ? c.safe
                              : metric == "d2g"  ? c.d2g
                                                 : c.ts;
      effect = m.difference;
      ci = m.ci;
      claim_p = m.p;
      if (metric == "suc" || metric == "safe") {
        const PairedOutcomes& t = metric == "suc" ? c.suc_table : c.safe_table;
        seeds = mcnemar_seeds_needed(t);
        if (n > 0) {
          cell_value = 100.0 * static_cast<double>(t.both + t.first_only) / static_cast<double>(n);
          reference_value = 100.0 * static_cast<double>(t.both + t.second_only) / static_cast<double>(n);
        }
      } else {
        seeds = paired_mean_seeds_needed(metric == "d2g" ? c.d2g_differences : c.ts_differences);
        cell_value = metric == "d2g" ? c.group_d2g : c.group_ts;
        reference_value = metric == "d2g" ? c.baseline_d2g : c.baseline_ts;
      }
      const char* pattern = rate ? "%.0f %%" : unit == "m" ? "%.3f" : "%.1f";
      entry["level"] = nullptr;
      entry["baseline"] = baseline.text;
      entry["ours"] = format(pattern, cell_value) + " vs " + format(pattern, reference_value) +
                      (rate ? std::string() : " " + unit) + " (" + std::to_string(n) +
                      (n == 1 ? " pair)" : " pairs)");
    }
    if (n < 2) claim_p = kNaN;  // fewer than two seeds decide nothing
    entry["n"] = n;
    entry["unit"] = unit;
    entry["cell_value"] = number_or_null(cell_value);
    entry["reference_value"] = number_or_null(reference_value);
    entry["effect"] = number_or_null(effect);
    entry["effect_ci95"] = ci.defined() ? json::array({ci.low, ci.high}) : json::array({nullptr, nullptr});
    entry["p"] = number_or_null(claim_p);
    entry["seeds_needed"] = seeds ? json(*seeds) : json();
    p.push_back(claim_p);
    report.claims.push_back(entry);
  }
  const std::vector<double> adjusted = holm_adjusted(p);
  for (size_t i = 0; i < report.claims.size(); ++i) {
    json& entry = report.claims[i];
    entry["p_holm"] = number_or_null(adjusted[i]);
    const json& ci = entry.at("effect_ci95");
    std::string verdict = "inconclusive";
    if (!ci[0].is_null() && std::isfinite(adjusted[i]) && adjusted[i] < 0.05) {
      const bool above = ci[0].get<double>() > 0.0, below = ci[1].get<double>() < 0.0;
      const bool higher = entry.at("direction") == "higher";
      if ((higher && above) || (!higher && below)) verdict = "holds";
      if ((higher && below) || (!higher && above)) verdict = "contradicted";
    }
    entry["verdict"] = verdict;
    (verdict == "holds"          ? report.holds
     : verdict == "contradicted" ? report.contradicted
                                 : report.inconclusive)++;
  }
  return report;
}

std::string claims_markdown(const ClaimsReport& report, const BootstrapSettings& settings) {
  std::ostringstream out;
  out << report.claims.size() << " claims: " << report.holds << " hold, " << report.contradicted
      << " contradicted, " << report.inconclusive << " inconclusive.\n\n"
      << "| # | claim | source | experiment | paper | ours | effect [95 % CI] | p (Holm) | verdict |\n"
      << "|---|---|---|---|---|---|---|---|---|\n";
  int number = 0;
  for (const json& c : report.claims) {
    const std::string unit = c.at("unit").get<std::string>();
    const char* pattern = unit == "%" ? "%+.1f" : unit == "m" ? "%+.4f" : "%+.1f";
    auto value = [&](const json& v) {
      return v.is_null() ? std::string("-") : format(pattern, v.get<double>());
    };
    const std::string effect_unit = unit == "%" ? " points" : " " + unit;
    std::string effect = value(c.at("effect"));
    if (!c.at("effect_ci95")[0].is_null()) {
      effect += " [" + value(c.at("effect_ci95")[0]) + ", " + value(c.at("effect_ci95")[1]) + "]";
    }
    if (effect != "-") effect += effect_unit;
    std::string p = "-";
    if (!c.at("p").is_null()) {
      p = format("%.2g", c.at("p").get<double>()) + " (" + format("%.2g", c.at("p_holm").get<double>()) + ")";
    }
    const std::string verdict = c.at("verdict").get<std::string>();
    std::string verdict_text = "**" + verdict + "**";
    if (verdict == "inconclusive") {
      const std::string what = c.at("level").is_null() ? " seeds" : " episodes";
      const long long n = c.at("n").get<long long>();
      std::string why;
      if (!c.at("seeds_needed").is_null()) {
        why = "about " + std::to_string(c.at("seeds_needed").get<long long>()) + what + " would decide it";
      } else if (n < 2) {
        why = "too few" + what + " to test";
      } else {
        why = "no effect observed, so no number of" + what + " decides it";
      }
      verdict_text = "inconclusive: " + why + " (" + std::to_string(n) + " now)";
    }
    const std::string against =
        c.at("level").is_null() ? "against " + c.at("baseline").get<std::string>() : "against the level";
    out << "| " << ++number << " | " << c.at("claim").get<std::string>() << " (`"
        << c.at("id").get<std::string>() << "`: " << c.at("metric").get<std::string>() << " "
        << c.at("direction").get<std::string>() << ", `" << c.at("cell").get<std::string>() << "` " << against
        << ") | " << c.at("source").get<std::string>() << " | " << c.at("experiment").get<std::string>()
        << " | " << c.at("paper").get<std::string>() << " | " << c.at("ours").get<std::string>() << " | "
        << effect << " | " << p << " | " << verdict_text << " |\n";
  }
  out << "\nOurs: the cell against its baseline on the seeds both ran (pairs; a cell over several strata "
         "pairs "
         "stratum by stratum), or the cell's episodes against a level. Effect: cell minus baseline (or "
         "level); "
         "SUC and SAFE in points with Newcombe's (1998) method 10 interval (against a level: Wilson's) and "
         "the "
         "exact McNemar p (exact binomial p); D2G and TS: mean paired difference, percentile bootstrap "
         "interval ("
      << settings.resamples << " resamples, seed " << settings.seed
      << "), Wilcoxon signed-rank p (SciPy 1.10's). p (Holm): raw, and adjusted over the "
      << report.claims.size()
      << " claims. Verdict: holds when the interval lies on the claimed side of 0 and the adjusted p < 0.05, "
         "contradicted when both hold for the other side, inconclusive otherwise; its seeds are what 80 % "
         "power "
         "at the observed effect needs (Connor 1987 for paired rates; the normal approximation for a level; "
         "the "
         "paired z test over the signed-rank test's efficiency 3/pi for D2G and TS).\n";
  return out.str();
}

json claims_json(const ClaimsReport& report, const BootstrapSettings& settings) {
  return {{"claims", report.claims},
          {"folders", report.folders},
          {"holds", report.holds},
          {"contradicted", report.contradicted},
          {"inconclusive", report.inconclusive},
          {"bootstrap", bootstrap_json(settings)}};
}

}  // namespace hipbot::experiments
