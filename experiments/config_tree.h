#pragma once
// The one reader of config text (run configs, experiment files, `--set` values): YAML to the
// JSON tree that the schemas read (blending/parameters.h). Scalars are typed as YAML 1.2's core
// schema types them (integer, float, true/false, null, else string); .inf / -.inf stay the
// strings ".inf" / "-.inf" and .nan the string ".nan" (refused by every number key). A quoted
// scalar is always a string. Duplicate keys and non-scalar keys are refused.

#include <nlohmann/json.hpp>
#include <string>

#include "blending/parameters.h"

namespace hipbot::experiments {

// Throws blending::ConfigError "<what>: reason".
nlohmann::json parse_yaml_config(const std::string& text, const std::string& what);
nlohmann::json read_yaml_config_file(const std::string& path, const std::string& what);
// One scalar as the reader types it ("10" -> 10, "true" -> true, "abc" -> "abc").
nlohmann::json parse_yaml_scalar(const std::string& text);

}  // namespace hipbot::experiments
