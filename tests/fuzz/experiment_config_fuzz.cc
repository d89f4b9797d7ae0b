// Fuzz target: the experiment-config reader (load_experiment) and the run-config reader it uses
// (apply_run_config). A refusal is a ConfigError naming the key; anything else escaping, a
// crash, a hang or a sanitizer report is a finding.
#include <cstdint>
#include <string>

#include "experiments/run_config.h"
#include "experiments/sweep.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hipbot::experiments;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)load_experiment(text);
  } catch (const ConfigError&) {
  }
  RunSpec spec;
  try {
    apply_run_config(text, spec);
  } catch (const ConfigError&) {
  }
  return 0;
}
