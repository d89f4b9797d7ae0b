#include "core/schema.h"

#include <cmath>
#include <map>
#include <sstream>

namespace hipbot::core {

bool NumberRange::contains(double x) const {
  if (std::isnan(x)) return false;
  const bool above = min_open ? x > min : x >= min;
  const bool below = max_open ? x < max : x <= max;
  return above && below;
}

namespace {
std::string number_text(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::ostringstream out;
  out << x;
  return out.str();
}
}  // namespace

std::string NumberRange::text() const {
  return std::string(min_open ? "(" : "[") + number_text(min) + ", " + number_text(max) +
         (max_open ? ")" : "]");
}

std::string join_names(const std::vector<std::string>& names, const char* separator) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : separator) + n;
  return out;
}

bool config_number(const nlohmann::json& value, double& x) {
  if (value.is_number()) {
    x = value.get<double>();
    return !std::isnan(x);
  }
  if (!value.is_string()) return false;
  const std::string& s = value.get_ref<const std::string&>();
  if (s == ".inf" || s == "+.inf" || s == ".Inf" || s == ".INF" || s == "inf") {
    x = kUnbounded;
    return true;
  }
  if (s == "-.inf" || s == "-.Inf" || s == "-.INF" || s == "-inf") {
    x = -kUnbounded;
    return true;
  }
  return false;
}

nlohmann::json config_value(double x) {
  if (std::isinf(x)) return x > 0 ? ".inf" : "-.inf";
  return x;
}

std::string value_text(const nlohmann::json& value) {
  return value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::vector<std::string> leaf_keys(const nlohmann::json& section) {
  std::vector<std::string> out;
  if (!section.is_object()) return out;
  for (const auto& [key, value] : section.items()) {
    if (value.is_object()) {
      for (const std::string& inner : leaf_keys(value)) out.push_back(key + "." + inner);
    } else {
      out.push_back(key);
    }
  }
  return out;
}

const nlohmann::json* find_dotted(const nlohmann::json& section, const std::string& dotted) {
  // A key may hold dots itself ("latency.fixed_ms: 1" under `episode`, as the schemas read it):
  // each prefix of the name that ends at a dot is tried as a key, the shortest first, so that
  // every name leaf_keys gives is found.
  if (!section.is_object()) return nullptr;
  for (size_t end = dotted.find('.');; end = dotted.find('.', end + 1)) {
    const auto it = section.find(dotted.substr(0, end));
    if (it != section.end()) {
      if (end == std::string::npos) return &*it;
      if (const nlohmann::json* found = find_dotted(*it, dotted.substr(end + 1))) return found;
    }
    if (end == std::string::npos) return nullptr;
  }
}

void set_dotted(nlohmann::json& section, const std::string& dotted, nlohmann::json value) {
  nlohmann::json* node = &section;
  size_t start = 0;
  while (true) {
    const size_t dot = dotted.find('.', start);
    const std::string part = dotted.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (part.empty()) throw ConfigError(dotted + ": an empty name in a dotted key");
    if (node->is_null()) *node = nlohmann::json::object();
    if (!node->is_object()) {
      throw ConfigError(dotted.substr(0, start - 1) + ": holds a value, so '" + dotted + "' cannot be set");
    }
    if (dot == std::string::npos) {
      (*node)[part] = std::move(value);
      return;
    }
    node = &(*node)[part];
    start = dot + 1;
  }
}

nlohmann::json SectionSchema::defaults() const {
  nlohmann::json out = nlohmann::json::object();
  for (const KeyInfo& k : keys()) set_dotted(out, k.name, k.default_value);
  return out;
}

bool SectionSchema::has_key(const std::string& dotted) const {
  for (const KeyInfo& k : keys()) {
    if (k.name == dotted) return true;
  }
  return false;
}

std::string SectionSchema::defaults_yaml(int indent) const {
  // Keys in their stated order, each nested mapping opened where its first key appears.
  std::ostringstream out;
  std::vector<std::string> open;  // the mapping path written so far
  for (const KeyInfo& k : keys()) {
    std::vector<std::string> parts;
    std::stringstream split(k.name);
    for (std::string part; std::getline(split, part, '.');) parts.push_back(part);
    size_t common = 0;
    while (common < open.size() && common + 1 < parts.size() && open[common] == parts[common]) ++common;
    open.resize(common);
    for (size_t d = common; d + 1 < parts.size(); ++d) {
      out << std::string(indent + 2 * d, ' ') << parts[d] << ":\n";
      open.push_back(parts[d]);
    }
    // Strings unquoted (names, and ".inf" which YAML reads as infinity), but the empty one (a bare
    // key is YAML's null).
    const std::string value = !k.default_value.is_string() ? k.default_value.dump()
                              : k.default_value.get<std::string>().empty()
                                  ? "\"\""
                                  : k.default_value.get<std::string>();
    std::string line = std::string(indent + 2 * (parts.size() - 1), ' ') + parts.back() + ": " + value;
    const size_t column = 36;
    line += std::string(line.size() < column ? column - line.size() : 1, ' ');
    out << line << "# " << k.meaning << (k.type == "flag" ? "" : "; " + k.range) << '\n';
  }
  return out.str();
}

}  // namespace hipbot::core
