// Fuzz target: the experiment-config reader (load_experiment) and the run-config reader it uses
// (resolve_run_config). A refusal is a ConfigError naming the key; anything else escaping, a
// crash, a hang or a sanitizer report is a finding.
#include <cstdint>
#include <string>

#include "envs/builtins.h"
#include "experiments/config_tree.h"
#include "experiments/run_config.h"
#include "experiments/sweep.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hipbot::experiments;
  hipbot::register_builtins();  // once; the registries start empty
  const std::string text(reinterpret_cast<const char*>(data), size);
  // A `plugins:` list loads shared libraries named by the input: not something to fuzz with.
  if (text.find("plugins") != std::string::npos) return 0;
  // An alias bomb is refused at the reader's limits (1e6 values, 64 MiB) in time linear in them:
  // right (config_tree_test checks it), but seconds per input under ASan, where the campaign
  // would spend its time. An input of at most 4 KB (scripts/fuzz.sh) expands past 64 KiB or 10 000
  // values only through aliases: it is read with those limits and ends there.
  try {
    (void)parse_yaml_config(text, "config", ExpansionLimits{10'000, 64u << 10});
  } catch (const ConfigError& error) {
    if (std::string(error.what()).find("the document expands to more than") != std::string::npos) return 0;
  }
  try {
    (void)load_experiment(text);
  } catch (const ConfigError&) {
  }
  try {
    (void)resolve_run_config(parse_yaml_config(text, "config"));
  } catch (const ConfigError&) {
  }
  return 0;
}
