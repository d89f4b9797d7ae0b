#pragma once
/// \file
/// Parameter schemas: every key of a parameter struct is stated once (its dotted name, the member
/// it sets, its range and its meaning). The config reader, the defaults file (`hipbot config
/// --defaults`), `hipbot worlds|blenders --json` and every check derive from that statement.
///
/// A config section is a JSON object (YAML files are converted once, experiments/config_tree.h).
/// Values: numbers as JSON numbers, and the infinities as the strings ".inf" / "-.inf" (YAML's
/// spelling, which survives a JSON round trip). NaN is never a value; an infinity only where the
/// key's range is closed at it. Every refusal is a ConfigError `<full.dotted.key>: reason`.

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hipbot::core {

/// A refused config value, file or name: what() is one line `<full.dotted.key>: reason` (the
/// tool's exit code 2, Python's ValueError).
class ConfigError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;  ///< From the message `key: reason`.
};

/// Infinity: the open end of a range, and a key's value where infinity means something.
inline constexpr double kUnbounded = std::numeric_limits<double>::infinity();

/// The values a number key takes: [min, max] with either end open; an infinite end that is
/// closed admits the infinity itself.
struct NumberRange {
  double min = 0.0;         ///< the lower end
  double max = kUnbounded;  ///< the upper end
  bool min_open = false;    ///< min itself is outside
  bool max_open = false;    ///< max itself is outside

  /// True when x lies in the range; never for NaN.
  bool contains(double x) const;
  /// The range as the listings show it: "(0, 1e+04]", "[0, inf]".
  std::string text() const;
};
/// (0, max]: most physical quantities.
inline NumberRange positive(double max) { return {0.0, max, true, false}; }
/// [0, max].
inline NumberRange non_negative(double max) { return {0.0, max, false, false}; }
/// [min, max].
inline NumberRange closed(double min, double max) { return {min, max, false, false}; }

/// One name per value of an enum, in the order they are listed (a choice key's values).
template <typename Enum>
using NameTable = std::vector<std::pair<Enum, const char*>>;

/// The name of `value` in `table`, or "unknown" when the table lacks it.
template <typename Enum>
std::string_view name_of(const NameTable<Enum>& table, Enum value) {
  for (const auto& [v, name] : table) {
    if (v == value) return name;
  }
  return "unknown";
}
/// The names joined by `separator` ("a | b | c").
std::string join_names(const std::vector<std::string>& names, const char* separator = " | ");

/// A number from a config value: a JSON number, or ".inf" / "-.inf" (and YAML's other spellings
/// of infinity); false for anything else, NaN included.
bool config_number(const nlohmann::json& value, double& x);
/// The config value of x: a JSON number, or ".inf" / "-.inf".
nlohmann::json config_value(double x);
/// A value as a refusal message quotes it: its JSON text, each byte that is not UTF-8 shown as
/// U+FFFD. A YAML file can hold such bytes in a string, and a message must never throw.
std::string value_text(const nlohmann::json& value);

/// One key of a section, type-erased; its default is the value in the default-constructed struct.
struct KeyInfo {
  std::string name;              ///< dotted, relative to the section
  std::string type;              ///< number | integer | flag | choice | text (or a value key's own)
  std::string range;             ///< "(0, 1]", "a | b", ...
  std::string meaning;           ///< what the key means, with its unit
  nlohmann::json default_value;  ///< the value in the default-constructed struct
};

/// What a section exposes without its struct: its keys, validation and defaults.
class SectionSchema {
 public:
  virtual ~SectionSchema() = default;  ///< Schemas are held through this interface.
  /// Every key, in the order they were stated.
  virtual std::vector<KeyInfo> keys() const = 0;
  /// Checks `section` without keeping it.
  /// \throws ConfigError naming `path`.key for an unknown key, a wrong type or a value out of
  /// range.
  virtual void validate(const nlohmann::json& section, const std::string& path) const = 0;
  /// The section at its defaults, nested by the dotted names.
  nlohmann::json defaults() const;
  /// The section at its defaults as YAML lines indented by `indent` spaces, each with its meaning.
  std::string defaults_yaml(int indent) const;
  /// True when the section states the dotted key.
  bool has_key(const std::string& dotted) const;
};

/// The dotted names of the leaves of a section ({"a": {"b": 1}} -> "a.b").
std::vector<std::string> leaf_keys(const nlohmann::json& section);
/// The value at a dotted name, or null when there is none. A key may itself hold dots
/// ({"latency.fixed_ms": 1} as {"latency": {"fixed_ms": 1}}), as the schemas read it.
const nlohmann::json* find_dotted(const nlohmann::json& section, const std::string& dotted);
/// Sets `dotted` in `section` to `value` (creating the mappings on the way).
/// \throws ConfigError when a prefix of it holds a value, not a mapping.
void set_dotted(nlohmann::json& section, const std::string& dotted, nlohmann::json value);

/// `T` in a parameter that template argument deduction must not look at (Schema::choice's field).
template <typename T>
struct NonDeduced {
  using type = T;  ///< T itself
};

/// The schema of a parameter struct `T`: its keys, each stated once by a builder call (number,
/// integer, flag, text, choice, value) with its dotted name, the member it sets, its range and
/// its meaning, and checks across keys. Reading is all or nothing: a refused section leaves the
/// struct as it was.
/// \tparam T a default-constructible struct; its default values are the keys' defaults.
template <typename T>
class Schema final : public SectionSchema {
 public:
  /// A key's member of `T`, as a function returning a reference to it.
  template <typename V>
  using Field = std::function<V&(T&)>;

  /// A number key (double) in `range`; infinity only where the range is closed at it.
  Schema& number(std::string name, Field<double> field, NumberRange range, std::string meaning) {
    const std::string range_text = range.text();
    add(
        std::move(name), "number", range_text, std::move(meaning),
        [field, range, range_text](T& t, const nlohmann::json& v, const std::string& where) {
          double x;
          if (!config_number(v, x)) fail(where, "must be a number (got " + value_text(v) + ")");
          if (!range.contains(x)) fail(where, out_of_range(range_text, config_value(x)));
          field(t) = x;
        },
        [field](const T& t) { return config_value(field(const_cast<T&>(t))); }, /*subtree=*/false,
        [field, range, range_text](const T& t) {
          const double x = field(const_cast<T&>(t));
          return range.contains(x) ? std::string() : out_of_range(range_text, config_value(x));
        });
    return *this;
  }

  /// An integer key in [min, max]; an integral JSON floating-point value (1e4, 3.0) is taken as
  /// the integer it is.
  template <typename Int>
  Schema& integer(std::string name, Field<Int> field, long long min, long long max, std::string meaning) {
    const std::string range_text = "[" + std::to_string(min) + ", " + std::to_string(max) + "]";
    add(
        std::move(name), "integer", range_text, std::move(meaning),
        [field, min, max, range_text](T& t, const nlohmann::json& v, const std::string& where) {
          bool fits = false;
          if (v.is_number_integer()) {
            // Compared as signed and unsigned apart: a huge unsigned value must not wrap.
            fits = v.is_number_unsigned() ? v.get<std::uint64_t>() <= static_cast<std::uint64_t>(max)
                                          : v.get<long long>() >= min && v.get<long long>() <= max;
          } else if (v.is_number_float() && std::floor(v.get<double>()) == v.get<double>()) {
            const double x = v.get<double>();
            fits = x >= static_cast<double>(min) && x <= static_cast<double>(max);
          } else {
            fail(where, "must be an integer (got " + value_text(v) + ")");
          }
          if (!fits) fail(where, out_of_range(range_text, v));
          field(t) = v.is_number_integer() ? static_cast<Int>(v.get<long long>())
                                           : static_cast<Int>(v.get<double>());
        },
        [field](const T& t) { return nlohmann::json(field(const_cast<T&>(t))); }, /*subtree=*/false,
        [field, min, max, range_text](const T& t) {
          const auto x = static_cast<long long>(field(const_cast<T&>(t)));
          return x >= min && x <= max ? std::string() : out_of_range(range_text, nlohmann::json(x));
        });
    return *this;
  }

  /// A true/false key.
  Schema& flag(std::string name, Field<bool> field, std::string meaning) {
    add(
        std::move(name), "flag", "true | false", std::move(meaning),
        [field](T& t, const nlohmann::json& v, const std::string& where) {
          if (!v.is_boolean()) fail(where, "must be true or false (got " + value_text(v) + ")");
          field(t) = v.get<bool>();
        },
        [field](const T& t) { return nlohmann::json(field(const_cast<T&>(t))); });
    return *this;
  }

  /// A free-text key; `check` (if set) returns "" or the reason a value is refused. `range` is
  /// what the listings show.
  Schema& text(std::string name, Field<std::string> field, std::string range, std::string meaning,
               std::function<std::string(const std::string&)> check = {}) {
    add(
        std::move(name), "text", std::move(range), std::move(meaning),
        [field, check](T& t, const nlohmann::json& v, const std::string& where) {
          if (!v.is_string()) fail(where, "must be a string (got " + value_text(v) + ")");
          if (check) {
            const std::string reason = check(v.get<std::string>());
            if (!reason.empty()) fail(where, reason);
          }
          field(t) = v.get<std::string>();
        },
        [field](const T& t) { return nlohmann::json(field(const_cast<T&>(t))); });
    return *this;
  }

  /// A key whose value is one of the names of `table`.
  template <typename Enum>
  Schema& choice(std::string name, typename NonDeduced<Field<Enum>>::type field, NameTable<Enum> table,
                 std::string meaning) {
    std::vector<std::string> names;
    for (const auto& entry : table) names.emplace_back(entry.second);
    const std::string range_text = join_names(names);
    add(
        std::move(name), "choice", range_text, std::move(meaning),
        [field, table, range_text](T& t, const nlohmann::json& v, const std::string& where) {
          if (v.is_string()) {
            for (const auto& [value, n] : table) {
              if (v.get<std::string>() == n) {
                field(t) = value;
                return;
              }
            }
          }
          fail(where, "unknown value " + value_text(v) + " (one of " + range_text + ")");
        },
        [field, table](const T& t) {
          return nlohmann::json(std::string(name_of(table, field(const_cast<T&>(t)))));
        });
    return *this;
  }

  /// A key whose value may be any JSON value, a list or a mapping of free keys included: `parse`
  /// converts it, throwing ConfigError naming `where` (or a place inside it) for a value it
  /// refuses; `write` gives a value's JSON (the listed default). `type` and `range` are what the
  /// listings show.
  template <typename V>
  Schema& value(std::string name, typename NonDeduced<Field<V>>::type field, std::string type,
                std::string range, std::string meaning,
                std::function<V(const nlohmann::json&, const std::string& where)> parse,
                std::function<nlohmann::json(const V&)> write) {
    add(
        std::move(name), std::move(type), std::move(range), std::move(meaning),
        [field, parse](T& t, const nlohmann::json& v, const std::string& where) {
          field(t) = parse(v, where);
        },
        [field, write](const T& t) { return write(field(const_cast<T&>(t))); }, /*subtree=*/true);
    return *this;
  }

  /// A key that sets several members (or reads its value in a way value() cannot): `read` takes
  /// the key's value, whatever its JSON type, throwing ConfigError naming `where` (or a place inside
  /// it) for a value it refuses; `write` gives the listed default.
  Schema& custom(std::string name, std::string type, std::string range, std::string meaning,
                 std::function<void(T&, const nlohmann::json&, const std::string& where)> read,
                 std::function<nlohmann::json(const T&)> write) {
    add(std::move(name), std::move(type), std::move(range), std::move(meaning), std::move(read),
        std::move(write), /*subtree=*/true);
    return *this;
  }

  /// A check across keys, run after every key was read: "" or "<key>: reason" (key relative).
  Schema& check(std::function<std::string(const T&)> cross_check) {
    checks_.push_back(std::move(cross_check));
    return *this;
  }

  /// Reads `section` (a mapping, or null for no change) on top of `value`, all or nothing; `path`
  /// is the section's dotted place in the whole config, named in the messages.
  /// \throws ConfigError `<path>.<key>: reason` for an unknown key, a wrong type, a value out of
  /// range or a failed check; `value` is then unchanged.
  void read(const nlohmann::json& section, const std::string& path, T& value) const {
    if (section.is_null()) return;
    if (!section.is_object()) fail(path.empty() ? "config" : path, "must be a mapping of keys to values");
    T next = value;
    read_tree(section, "", path, next);
    for (const auto& c : checks_) {
      const std::string reason = c(next);
      if (!reason.empty()) throw ConfigError(path.empty() ? reason : path + "." + reason);
    }
    value = std::move(next);
  }
  /// `section` read on top of the defaults (a default-constructed T).
  /// \throws ConfigError as read() does.
  T parse(const nlohmann::json& section, const std::string& path) const {
    T value{};
    read(section, path, value);
    return value;
  }

  /// For a value set in code rather than read: "" when every number and integer member of `value`
  /// is in its key's range and every check() holds, else "<key>: reason" (key relative), worded as
  /// read() words it. Allocates nothing when all is well.
  std::string refusal(const T& value) const {
    for (const Key& k : keys_) {
      if (!k.check_value) continue;
      std::string reason = k.check_value(value);
      if (!reason.empty()) return k.name + ": " + reason;
    }
    for (const auto& c : checks_) {
      std::string reason = c(value);
      if (!reason.empty()) return reason;
    }
    return {};
  }

  std::vector<KeyInfo> keys() const override {
    const T defaults{};
    std::vector<KeyInfo> out;
    for (const Key& k : keys_) out.push_back({k.name, k.type, k.range, k.meaning, k.write(defaults)});
    return out;
  }
  void validate(const nlohmann::json& section, const std::string& path) const override {
    T scratch{};
    read(section, path, scratch);
  }

 private:
  struct Key {
    std::string name, type, range, meaning;
    std::function<void(T&, const nlohmann::json&, const std::string&)> read;
    std::function<nlohmann::json(const T&)> write;
    bool subtree = false;  // takes a mapping as its value (value()); other keys stop at leaves
    std::function<std::string(const T&)> check_value;  // numbers and integers: "" or the refusal
  };

  // The leaves of `node` (at dotted `prefix` of the section at `path`) in name order, each read
  // by its key; a subtree key takes its whole value.
  void read_tree(const nlohmann::json& node, const std::string& prefix, const std::string& path,
                 T& next) const {
    for (const auto& [name, v] : node.items()) {
      const std::string dotted = prefix.empty() ? name : prefix + "." + name;
      const Key* k = find(dotted);
      if (k != nullptr && (k->subtree || !v.is_object())) {
        k->read(next, v, join(path, dotted));
      } else if (v.is_object()) {
        read_tree(v, dotted, path, next);
      } else {
        fail(join(path, dotted), unknown_key_reason(dotted));
      }
    }
  }

  [[noreturn]] static void fail(const std::string& where, const std::string& reason) {
    throw ConfigError(where + ": " + reason);
  }
  static std::string out_of_range(const std::string& range_text, const nlohmann::json& got) {
    return "must be in " + range_text + " (got " + value_text(got) + ")";
  }
  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  void add(std::string name, std::string type, std::string range, std::string meaning,
           std::function<void(T&, const nlohmann::json&, const std::string&)> read,
           std::function<nlohmann::json(const T&)> write, bool subtree = false,
           std::function<std::string(const T&)> check_value = {}) {
    if (find(name) != nullptr) throw std::logic_error("schema: key '" + name + "' stated twice");
    keys_.push_back({std::move(name), std::move(type), std::move(range), std::move(meaning), std::move(read),
                     std::move(write), subtree, std::move(check_value)});
  }
  const Key* find(const std::string& name) const {
    for (const Key& k : keys_) {
      if (k.name == name) return &k;
    }
    return nullptr;
  }
  // A mapping where a value belongs, a value where a mapping belongs, or a name nobody states.
  std::string unknown_key_reason(const std::string& key) const {
    for (const Key& k : keys_) {
      if (key.rfind(k.name + ".", 0) == 0) return "must be a value, not a mapping";
      if (k.name.rfind(key + ".", 0) == 0) return "must be a mapping of keys to values";
    }
    const size_t dot = key.rfind('.');
    const std::string parent = dot == std::string::npos ? "" : key.substr(0, dot + 1);
    std::set<std::string> here;
    for (const Key& k : keys_) {
      if (k.name.rfind(parent, 0) == 0)
        here.insert(k.name.substr(parent.size(), k.name.find('.', parent.size()) - parent.size()));
    }
    if (here.empty()) return "unknown key (this section has no keys)";
    return "unknown key (known here: " + join_names({here.begin(), here.end()}, ", ") + ")";
  }

  std::vector<Key> keys_;
  std::vector<std::function<std::string(const T&)>> checks_;
};

}  // namespace hipbot::core
