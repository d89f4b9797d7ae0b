#include "solvers/status.h"

#include <array>
#include <utility>

namespace hipbot::solvers {
namespace {
constexpr std::array<std::pair<Status, std::string_view>, 7> kNames{{
    {Status::kConverged, "converged"},
    {Status::kIterationLimit, "iteration_limit"},
    {Status::kTimeLimit, "time_limit"},
    {Status::kStalled, "stalled"},
    {Status::kNumericalFailure, "numerical_failure"},
    {Status::kInvalidInput, "invalid_input"},
    {Status::kNotAvailable, "not_available"},
}};
}  // namespace

std::string_view to_string(Status status) {
  for (const auto& [value, name] : kNames) {
    if (value == status) return name;
  }
  return "unknown";
}

std::optional<Status> status_from_string(std::string_view text) {
  for (const auto& [value, name] : kNames) {
    if (name == text) return value;
  }
  return std::nullopt;
}

}  // namespace hipbot::solvers
