// `hipbot solvers`.
#include "experiments/cli/commands.h"

#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "solvers/solver_registry.h"

namespace hipbot::cli {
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

Command add_solvers_command(CLI::App& app) {
  auto as_json = std::make_shared<bool>(false);
  auto* list = app.add_subcommand("solvers", "List the registered solvers");
  list->add_flag("--json", *as_json, "one JSON array on one line");
  return {list, [as_json] { return list_solvers(*as_json); }};
}
}  // namespace hipbot::cli
