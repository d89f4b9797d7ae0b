#include "experiments/config_tree.h"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <vector>

namespace hipbot::experiments {
namespace {

using core::ConfigError;
using nlohmann::json;

json scalar(const YAML::Node& node) {
  const std::string& text = node.Scalar();
  if (node.Tag() == "!") return text;  // quoted
  static const std::regex integer(R"([-+]?[0-9]+)");
  static const std::regex number(R"([-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?)");
  if (std::regex_match(text, integer)) {
    errno = 0;
    const long long x = std::strtoll(text.c_str(), nullptr, 10);
    if (errno != ERANGE) return x;
    if (text[0] != '-') {
      errno = 0;
      const unsigned long long u = std::strtoull(text.c_str(), nullptr, 10);
      if (errno != ERANGE) return u;
    }
    return text;  // too large for an integer: refused by the key's type check
  }
  if (std::regex_match(text, number)) {
    const double x = std::strtod(text.c_str(), nullptr);
    if (std::isinf(x)) return text;  // overflows: refused as "must be a number"
    return x;
  }
  if (text == ".inf" || text == ".Inf" || text == ".INF" || text == "+.inf") return ".inf";
  if (text == "-.inf" || text == "-.Inf" || text == "-.INF") return "-.inf";
  if (text == ".nan" || text == ".NaN" || text == ".NAN") return ".nan";
  if (text == "true" || text == "True" || text == "TRUE") return true;
  if (text == "false" || text == "False" || text == "FALSE") return false;
  if (text == "null" || text == "Null" || text == "NULL" || text == "~" || text.empty()) return nullptr;
  return text;
}

// Aliases let a few hundred bytes stand for billions of values, or one long scalar for gigabytes
// ("billion laughs"); the tree is cut off, by values and by bytes, long before it could exhaust
// memory. Nesting is bounded too: no config is deeper than a few levels, and a parser's or a
// tree's recursion must not meet the stack's end.
constexpr size_t kMaxConfigBytes = 16u << 20;
constexpr size_t kMaxDepth = 256;

// What a document has expanded to so far.
struct Expansion {
  const ExpansionLimits& limits;
  size_t values = 0;
  size_t bytes = 0;  // of its scalars and keys
  size_t depth = 0;
};

std::string size_text(size_t bytes) {
  return bytes % (1u << 20) == 0 ? std::to_string(bytes >> 20) + " MiB" : std::to_string(bytes) + " bytes";
}

std::string place(const std::string& where) { return where.empty() ? std::string("config") : where; }

// Config values become JSON (episode keys, results rows), whose strings must be UTF-8, and a YAML
// file can hold any byte. The well-formed sequences of Unicode's table 3-7 (no overlong forms,
// surrogates or code points past U+10FFFF), which nlohmann's writer accepts too. Checked
// without allocating: aliases make the reader see each scalar many times.
size_t first_byte_not_utf8(const std::string& text) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
  const size_t n = text.size();
  auto in = [&](size_t k, unsigned lo, unsigned hi) { return k < n && bytes[k] >= lo && bytes[k] <= hi; };
  for (size_t k = 0; k < n;) {
    const unsigned lead = bytes[k];
    if (lead < 0x80) {
      ++k;
      continue;
    }
    size_t length = 0;
    bool ok = false;
    if (lead >= 0xC2 && lead <= 0xDF) {
      length = 2;
      ok = in(k + 1, 0x80, 0xBF);
    } else if (lead >= 0xE0 && lead <= 0xEF) {
      length = 3;
      const unsigned lo = lead == 0xE0 ? 0xA0 : 0x80, hi = lead == 0xED ? 0x9F : 0xBF;
      ok = in(k + 1, lo, hi) && in(k + 2, 0x80, 0xBF);
    } else if (lead >= 0xF0 && lead <= 0xF4) {
      length = 4;
      const unsigned lo = lead == 0xF0 ? 0x90 : 0x80, hi = lead == 0xF4 ? 0x8F : 0xBF;
      ok = in(k + 1, lo, hi) && in(k + 2, 0x80, 0xBF) && in(k + 3, 0x80, 0xBF);
    }
    if (!ok) return k;
    k += length;
  }
  return std::string::npos;
}

void require_utf8(const std::string& text, const std::string& where) {
  if (const size_t k = first_byte_not_utf8(text); k != std::string::npos) {
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(text[k]));
    throw ConfigError(place(where) + ": not UTF-8 text (byte " + byte + " at offset " + std::to_string(k) +
                      ")");
  }
}

json convert(const YAML::Node& node, const std::string& where, Expansion& expansion) {
  if (++expansion.values > expansion.limits.values) {
    throw ConfigError(place(where) + ": the document expands to more than " +
                      std::to_string(expansion.limits.values) + " values (through YAML aliases?)");
  }
  auto count_bytes = [&](size_t n) {
    expansion.bytes += n;
    if (expansion.bytes > expansion.limits.bytes) {
      throw ConfigError(place(where) + ": the document expands to more than " +
                        size_text(expansion.limits.bytes) + " (through YAML aliases?)");
    }
  };
  if (node.IsMap() || node.IsSequence()) {
    if (++expansion.depth > kMaxDepth) {
      throw ConfigError(place(where) + ": nested deeper than " + std::to_string(kMaxDepth) + " levels");
    }
  }
  struct Leave {
    Expansion& e;
    bool nested;
    ~Leave() {
      if (nested) --e.depth;
    }
  } leave{expansion, node.IsMap() || node.IsSequence()};
  switch (node.Type()) {
    case YAML::NodeType::Map: {
      json object = json::object();
      for (const auto& entry : node) {
        if (!entry.first.IsScalar())
          throw ConfigError((where.empty() ? "config" : where) + ": keys must be plain names");
        const std::string key = entry.first.Scalar();
        count_bytes(key.size());
        require_utf8(key, where.empty() ? "config (a key)" : where + " (a key)");
        const std::string path = where.empty() ? key : where + "." + key;
        if (object.contains(key)) throw ConfigError(path + ": duplicate key");
        object[key] = convert(entry.second, path, expansion);
      }
      return object;
    }
    case YAML::NodeType::Sequence: {
      json array = json::array();
      size_t k = 0;
      for (const auto& item : node)
        array.push_back(convert(item, where + "[" + std::to_string(k++) + "]", expansion));
      return array;
    }
    case YAML::NodeType::Scalar:
      count_bytes(node.Scalar().size());
      require_utf8(node.Scalar(), where);
      return scalar(node);
    default:
      return nullptr;
  }
}

}  // namespace

json parse_yaml_config(const std::string& text, const std::string& what, const ExpansionLimits& limits) {
  if (text.size() > kMaxConfigBytes) {
    throw ConfigError(what + ": larger than " + std::to_string(kMaxConfigBytes >> 20) +
                      " MiB; not a config file");
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& error) {
    throw ConfigError(what + ": malformed YAML: " + error.what());
  }
  try {
    Expansion expansion{limits};
    json tree = convert(root, "", expansion);
    return tree.is_null() ? json::object() : tree;  // an empty file changes nothing
  } catch (const YAML::Exception& error) {
    throw ConfigError(what + ": unexpected YAML shape: " + error.what());
  }
}

std::string read_config_text(const std::string& path, const std::string& field) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw ConfigError(field + ": '" + path + "' is a folder");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(field + ": cannot read '" + path + "'");
  // One byte over the cap, so that a longer file (or /dev/zero) is refused by the parser's size
  // check rather than read without end.
  std::string text(kMaxConfigBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<size_t>(in.gcount()));
  if (in.bad()) throw ConfigError(field + ": cannot read '" + path + "'");
  return text;
}

json read_yaml_config_file(const std::string& path, const std::string& what) {
  return parse_yaml_config(read_config_text(path, what), what + " '" + path + "'");
}

json parse_json_document(std::string_view text, const std::string& what) {
  // One frame per open object or array: the keys an object has seen and its last one, the index
  // of an array's next element. A frame's path is made only when an error names it, so memory
  // stays linear in the input; the depth is bounded, so a deep document is refused early.
  struct Frame {
    bool is_object;
    std::set<std::string> keys;
    std::string last_key;
    size_t next_index = 0;
  };
  std::vector<Frame> open;
  // The path of the value the parser is at ("options.tol", "C[2][0]").
  auto current_path = [&open]() {
    std::string path;
    for (const Frame& frame : open) {
      if (frame.is_object) {
        path += (path.empty() ? "" : ".") + frame.last_key;
      } else {
        path += "[" + std::to_string(frame.next_index) + "]";
      }
    }
    return path;
  };
  auto element_done = [&open] {
    if (!open.empty() && !open.back().is_object) ++open.back().next_index;
  };
  const json::parser_callback_t check = [&](int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        if (open.size() >= kMaxDepth) {
          const std::string path = current_path();
          throw ConfigError(what + ": nested deeper than " + std::to_string(kMaxDepth) + " levels (under " +
                            path.substr(0, path.find_first_of(".[", 1)) + ")");
        }
        open.push_back(Frame{event == json::parse_event_t::object_start, {}, {}});
        break;
      case json::parse_event_t::key: {
        Frame& object = open.back();
        object.last_key = parsed.get<std::string>();
        if (!object.keys.insert(object.last_key).second)
          throw ConfigError(current_path() + ": duplicate key");
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        open.pop_back();
        element_done();
        break;
      case json::parse_event_t::value:
        element_done();
        break;
    }
    return true;
  };
  try {
    return json::parse(text.begin(), text.end(), check);
  } catch (const json::exception& error) {  // syntax errors, and numbers beyond double range
    throw ConfigError(what + ": malformed JSON: " + error.what());
  }
}

json parse_yaml_scalar(const std::string& text) {
  try {
    const YAML::Node node = YAML::Load(text);
    if (node.IsScalar()) return scalar(node);
  } catch (const YAML::Exception&) {
  }
  return text;
}

}  // namespace hipbot::experiments
