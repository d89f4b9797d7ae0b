#pragma once
// How `hipbot worlds` and `hipbot blenders` list a config section's keys.

#include <nlohmann/json.hpp>
#include <string>

#include "blending/parameters.h"

namespace hipbot::cli {

// [{name, type, range, meaning, default}, ...]
nlohmann::json keys_json(const blending::SectionSchema& schema);
// One line per key: "  section.key = default  range: meaning".
void print_keys(const nlohmann::json& keys, const std::string& section);

}  // namespace hipbot::cli
