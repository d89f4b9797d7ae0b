#pragma once
/// \file
/// The one reader of config text (run configs, experiment files, `--set` values): YAML to the
/// JSON tree that the schemas read (core/schema.h). Scalars are typed as YAML 1.2's core
/// schema types them (integer, float, true/false, null, else string); .inf / -.inf stay the
/// strings ".inf" / "-.inf" and .nan the string ".nan" (refused by every number key). A quoted
/// scalar is always a string. Duplicate keys and non-scalar keys are refused, and so are documents
/// over 16 MiB, expanding (through aliases) to over a million values or over 64 MiB of scalars and
/// keys, or nested deeper than 256 levels (the JSON reader below refuses the same depth).

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "core/schema.h"

namespace hipbot::experiments {

/// What a YAML document may expand to through its aliases. Every config reader uses the defaults;
/// smaller limits serve a caller that must stay cheap (the fuzz harness screens its inputs so).
struct ExpansionLimits {
  size_t values = 1'000'000;  ///< values: scalars, mappings and sequences
  size_t bytes = 64u << 20;   ///< bytes of scalars and keys
};

/// YAML text as the JSON tree the schemas read (an empty text is an empty mapping); `what` names
/// the text in messages.
/// \throws core::ConfigError "<what>: reason" for malformed YAML and everything refused above.
nlohmann::json parse_yaml_config(const std::string& text, const std::string& what,
                                 const ExpansionLimits& limits = {});
/// A YAML file (read with read_config_text) as the JSON tree the schemas read; messages name
/// `what` and the path.
/// \throws core::ConfigError "<what> '<path>': reason".
nlohmann::json read_yaml_config_file(const std::string& path, const std::string& what);
/// A config file's text, read whole up to one byte past the size the reader takes (so /dev/zero
/// or a huge file is refused, not read without end).
/// \throws ConfigError "<field>: ..." for a folder or a file that cannot be read.
std::string read_config_text(const std::string& path, const std::string& field);
/// One scalar as the reader types it ("10" -> 10, "true" -> true, "abc" -> "abc").
nlohmann::json parse_yaml_scalar(const std::string& text);

/// A JSON document (the `hipbot solve` problem), refusing what nlohmann::json would accept
/// silently: a key given twice in one object (the parser keeps the last), and nesting deeper than
/// 256 levels (memory stays linear in the input).
/// \throws ConfigError "<path>: duplicate key" (path as "options.tol", "rows[2].x"), "<what>:
/// nested deeper than 256 levels (at <path>)" or "<what>: malformed JSON: ...".
nlohmann::json parse_json_document(std::string_view text, const std::string& what);

}  // namespace hipbot::experiments
