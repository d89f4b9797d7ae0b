#include "solvers/solver_options.h"

#include <limits>
#include <vector>

namespace hipbot::solvers {

const core::Schema<SolverOptions>& solver_options_schema() {
  using O = SolverOptions;
  static const core::Schema<O> schema = [] {
    core::Schema<O> s;
    s.integer<int>(
        "max_iter", [](O& o) -> int& { return o.max_iter; }, 1, std::numeric_limits<int>::max(),
        "iterations of the backend's main loop (Sinkhorn sweeps, Newton steps, Ipopt iterations, CEM "
        "rounds)");
    s.number(
        "tol", [](O& o) -> double& { return o.tol; }, {0.0, kInf, true, true},
        "stopping tolerance: optimality residual (unbalanced), marginal residual (balanced entropic); "
        "ignored by the exact LP; ipopt_uot passes it to Ipopt's tol");
    s.number(
        "time_limit_s", [](O& o) -> double& { return o.time_limit_s; }, core::positive(kInf),
        "wall-time budget of the solve in s (.inf = none)");
    s.flag(
        "trace", [](O& o) -> bool& { return o.trace; }, "record one trace row per stopping test");
    s.number(
        "gap_tol", [](O& o) -> double& { return o.gap_tol; }, {0.0, kInf, false, true},
        "> 0: also stop once the certified duality gap <= gap_tol max(1, |objective|) (the Sinkhorn, "
        "Newton and L-BFGS backends); 0 = off");
    s.flag(
        "round_plan", [](O& o) -> bool& { return o.round_plan; },
        "balanced: return the certificate's rounded feasible plan G instead of the backend's");
    s.flag(
        "duality_gap", [](O& o) -> bool& { return o.duality_gap; },
        "compute the certified duality gap (false: unknown, saves an O(nm) pass)");
    s.check([](const O& o) -> std::string {
      if (o.gap_tol > 0.0 && !o.duality_gap) return "gap_tol: needs the certificate (duality_gap true)";
      return {};
    });
    return s;
  }();
  return schema;
}

std::string SolverOptions::validate() const {
  std::string reason = solver_options_schema().refusal(*this);
  return reason.empty() ? reason : "options." + reason;
}

namespace {

// The common options' names, stated once by the schema, kept for the readers below.
const std::vector<std::string>& common_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const core::KeyInfo& key : solver_options_schema().keys()) out.push_back(key.name);
    return out;
  }();
  return names;
}

bool is_common(const std::string& key) {
  for (const std::string& name : common_names()) {
    if (name == key) return true;
  }
  return false;
}

}  // namespace

SolverOptions read_solver_options(const nlohmann::json& options) {
  if (!options.is_object()) throw core::ConfigError("options: must be a mapping of keys to values");
  SolverOptions read;
  bool only_common = true;  // the usual case (Python's tol=...): read as it is, without a copy
  for (const auto& item : options.items()) only_common = only_common && is_common(item.key());
  if (only_common) {
    solver_options_schema().read(options, "options", read);
    return read;
  }
  nlohmann::json common = nlohmann::json::object();
  for (const auto& [key, value] : options.items()) {
    if (is_common(key)) {
      common[key] = value;
    } else if (value.is_boolean() || value.is_number() || value.is_string()) {
      read.backend[key] = value;
    } else {
      throw core::ConfigError("options." + key + ": must be a number, true, false or a string (got " +
                              core::value_text(value) + ")");
    }
  }
  solver_options_schema().read(common, "options", read);
  return read;
}

std::string backend_options_refusal(const nlohmann::json& backend, const core::SectionSchema* schema,
                                    std::string_view solver_name) {
  if (backend.empty()) return {};
  if (!backend.is_object()) return "options: the backend's options must be a mapping of keys to values";
  std::vector<core::KeyInfo> own;
  if (schema != nullptr) own = schema->keys();
  for (const auto& [key, value] : backend.items()) {
    bool known = false;
    for (const core::KeyInfo& k : own) known = known || k.name == key;
    if (known) continue;
    std::string list;
    for (const core::KeyInfo& k : own) list += (list.empty() ? "" : ", ") + k.name;
    return "options." + key + ": unknown option for " + std::string(solver_name) +
           (list.empty() ? std::string(" (it takes no options of its own") : " (its own: " + list) +
           "; every solver's: " + core::join_names(common_names(), ", ") + ")";
  }
  try {
    schema->validate(backend, "options");
  } catch (const core::ConfigError& error) {
    return error.what();
  }
  return {};
}

}  // namespace hipbot::solvers
