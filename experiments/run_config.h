#pragma once
// YAML configuration of `hipbot run` (and of the experiment sweeps built on it). Every key is
// optional and defaults to the value documented in experiments/configs/run_defaults.yaml;
// an unknown key, a wrong type or an out-of-range value is refused with ConfigError naming the
// key's full path ("world.dt: must be > 0 (got -1)"), before anything runs.

#include <stdexcept>
#include <string>

#include "experiments/episode_run.h"

namespace hipbot::experiments {

class ConfigError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Applies the YAML text on top of `spec`. Throws ConfigError.
void apply_run_config(const std::string& yaml_text, RunSpec& spec);
// Reads the file and applies it; a missing or unreadable file is a ConfigError naming it.
void apply_run_config_file(const std::string& path, RunSpec& spec);

}  // namespace hipbot::experiments
