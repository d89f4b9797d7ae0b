#include "blending/control_loop.h"

#include <algorithm>
#include <numeric>

namespace hipbot::blending {

std::string_view to_string(ExecutionMode mode) {
  switch (mode) {
    case ExecutionMode::kSync: return "sync";
    case ExecutionMode::kAsyncSim: return "async-sim";
    case ExecutionMode::kAsyncReal: return "async-real";
  }
  return "unknown";
}

std::optional<ExecutionMode> execution_mode_from_string(std::string_view text) {
  for (auto mode : {ExecutionMode::kSync, ExecutionMode::kAsyncSim, ExecutionMode::kAsyncReal}) {
    if (to_string(mode) == text) return mode;
  }
  return std::nullopt;
}

double LatencyModel::latency_s(double measured_s) const {
  switch (kind) {
    case Kind::kMeasured: return measured_s;
    case Kind::kScaled: return measured_s * factor;
    case Kind::kFixed: return fixed_s;
  }
  return measured_s;
}

void summarise_latencies(std::vector<double> latencies, EpisodeMetrics& m) {
  if (latencies.empty()) return;
  const double mean = std::accumulate(latencies.begin(), latencies.end(), 0.0) / latencies.size();
  std::sort(latencies.begin(), latencies.end());
  const size_t p95 = static_cast<size_t>(std::ceil(0.95 * latencies.size())) - 1;
  m.latency_mean_ms = mean * 1e3;
  m.latency_p95_ms = latencies[std::min(p95, latencies.size() - 1)] * 1e3;
  m.planning_hz = mean > 0.0 ? 1.0 / mean : 0.0;
}

}  // namespace hipbot::blending
