#pragma once
// A service's parameters declared once, as rclcpp's declare_parameter with its
// descriptor or alpaqa's parameter tables do: one declaration per key gives its
// YAML key, its command-line option (--key, '_' written '-'), its type and range,
// its documentation, and where it lives in the config struct. The config file is
// read through it, the command line overrides through it by the same rules
// (service::add_parameter_options), and the table in services/README.md is
// generated from it (markdown(); a test compares), so no parameter can be read
// one way from the file and another from the command line, or documented apart.
//
//   const ParameterTable<PlannerConfig>& t = planner_parameters();
//   t.read(map, config);                              // every key optional
//   t.read_text(*t.find("deadline_ms"), "150", config, "--deadline-ms");
#include "gpgstack/config/node.hpp"
#include "gpgstack/names/name_table.hpp"

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace gpgstack::config {

template <class Config>
struct Parameter {
  std::string key;   ///< the YAML key, snake_case
  std::string type;  ///< what it takes, with its range: "integer 10 … 10000", "true or false"
  std::string doc;   ///< what it does, one sentence or two
  std::function<void(const Node&, Config&)> read;
  std::function<std::string(const Config&)> value;  ///< its value in `Config`, as YAML text
  /// Command-line text is taken as given, not read as YAML (text: a path may
  /// hold ": ").
  bool verbatim = false;

  /// The command-line option: "--" and the key with '-' for '_'.
  std::string option() const {
    std::string o = "--" + key;
    for (char& c : o)
      if (c == '_') c = '-';
    return o;
  }
};

template <class Config>
class ParameterTable {
 public:
  /// An integer member of any integral type, in [lo, hi] (which the type must hold).
  template <class Int>
  ParameterTable& integer(std::string key, Int Config::*member, std::int64_t lo, std::int64_t hi,
                          std::string doc) {
    static_assert(std::is_integral_v<Int> && !std::is_same_v<Int, bool>);
    return add(
        std::move(key), "integer " + range_text(lo, hi), std::move(doc),
        [member, lo, hi](const Node& n, Config& c) {
          c.*member = static_cast<Int>(n.integer_in(lo, hi));
        },
        [member](const Config& c) { return std::to_string(c.*member); });
  }
  /// A duration in whole milliseconds; the key ends in _ms.
  ParameterTable& milliseconds(std::string key, std::chrono::milliseconds Config::*member, int lo,
                               int hi, std::string doc) {
    return add(
        std::move(key), "ms " + range_text(lo, hi), std::move(doc),
        [member, lo, hi](const Node& n, Config& c) {
          c.*member = std::chrono::milliseconds(n.int_in(lo, hi));
        },
        [member](const Config& c) { return std::to_string((c.*member).count()); });
  }
  ParameterTable& number(std::string key, double Config::*member, double lo, double hi,
                         std::string doc) {
    return add(
        std::move(key), "number " + range_text(lo, hi), std::move(doc),
        [member, lo, hi](const Node& n, Config& c) { c.*member = n.number_in(lo, hi); },
        [member](const Config& c) { return number_text(c.*member); });
  }
  ParameterTable& boolean(std::string key, bool Config::*member, std::string doc) {
    return add(
        std::move(key), "true or false", std::move(doc),
        [member](const Node& n, Config& c) { c.*member = n.boolean(); },
        [member](const Config& c) { return std::string(c.*member ? "true" : "false"); });
  }
  ParameterTable& text(std::string key, std::string Config::*member, std::string doc) {
    add(
        std::move(key), "text", std::move(doc),
        [member](const Node& n, Config& c) { c.*member = n.text(); },
        [member](const Config& c) { return quoted(c.*member); });
    parameters_.back().verbatim = true;
    return *this;
  }
  template <class Enum, std::size_t N>
  ParameterTable& choice(std::string key, Enum Config::*member,
                         const names::NameTable<Enum, N>& names, std::string doc) {
    return add(
        std::move(key), names.alternatives(), std::move(doc),
        [member, &names](const Node& n, Config& c) { c.*member = n.choice(names); },
        [member, &names](const Config& c) { return std::string(names.name(c.*member)); });
  }

  /// Reads every key of the table that `map` has into `c` (all are optional);
  /// the caller finishes the map (unknown keys are its to refuse).
  void read(Map& map, Config& c) const {
    for (const Parameter<Config>& p : parameters_)
      if (std::optional<Node> v = map.optional(p.key)) p.read(*v, c);
  }
  /// Reads one value given as text (a command-line option, named `origin` in
  /// errors) by the rules of the file: "1e3" is an integer, "2.5" is not, "yes"
  /// is no boolean. Throws ConfigError "<origin> <text>: <reason>".
  void read_text(const Parameter<Config>& p, const std::string& text, Config& c,
                 const std::string& origin) const {
    static const auto where = std::make_shared<const std::string>("");
    try {
      const YAML::Node value = p.verbatim ? YAML::Node(text) : YAML::Load(text);
      if (!value.IsDefined() || value.IsNull())
        throw ConfigError(origin + " " + text + ": a value is needed");
      p.read(Node(value, where, origin, 0), c);
    } catch (const YAML::Exception& e) {
      throw ConfigError(origin + " " + text + ": " + e.msg);
    } catch (const ConfigError& e) {
      // Node's "<where>:<line>: <origin>: <reason>", said as the command line has it.
      const std::string what = e.what(), tag = origin + ": ";
      const std::size_t at = what.find(tag);
      if (at == std::string::npos) throw;
      throw ConfigError(origin + " " + text + ": " + what.substr(at + tag.size()));
    }
  }

  const std::vector<Parameter<Config>>& parameters() const { return parameters_; }
  /// The parameter of `key`, or nullptr.
  const Parameter<Config>* find(std::string_view key) const {
    for (const Parameter<Config>& p : parameters_)
      if (p.key == key) return &p;
    return nullptr;
  }

  /// The Markdown table of the parameters with their values in `defaults`:
  /// | key | option | takes | default | meaning |.
  std::string markdown(const Config& defaults) const {
    std::string out = "| key | option | takes | default | meaning |\n|---|---|---|---|---|\n";
    for (const Parameter<Config>& p : parameters_)
      out += "| `" + p.key + "` | `" + p.option() + "` | " + p.type + " | `" + p.value(defaults) +
             "` | " + p.doc + " |\n";
    return out;
  }

 private:
  ParameterTable& add(std::string key, std::string type, std::string doc,
                      std::function<void(const Node&, Config&)> read,
                      std::function<std::string(const Config&)> value) {
    parameters_.push_back({std::move(key), std::move(type), std::move(doc), std::move(read),
                           std::move(value), false});
    return *this;
  }
  template <class T>
  static std::string range_text(T lo, T hi) {
    if constexpr (std::is_floating_point_v<T>)
      return number_text(lo) + " … " + number_text(hi);
    else
      return std::to_string(lo) + " … " + std::to_string(hi);
  }
  static std::string number_text(double v) {
    std::string s = std::to_string(v);  // fixed, 6 decimals: trim the zeros
    while (s.size() > 1 && s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
    return s;
  }
  static std::string quoted(const std::string& s) { return "\"" + s + "\""; }

  std::vector<Parameter<Config>> parameters_;
};

/// Reads the config file at `path` through `table` (every key optional, any other
/// refused) and checks the values together with `check` (empty: they fit; else
/// the reason, reported at the file's top). Throws ConfigError "file:line: key:
/// reason".
template <class Config>
Config load_config(const std::string& path, const ParameterTable<Config>& table,
                   std::string (*check)(const Config&) = nullptr) {
  const Document doc = Document::load(path);
  Map map = doc.root().map();
  Config c;
  table.read(map, c);
  map.finish();
  if (check != nullptr)
    if (const std::string e = check(c); !e.empty()) doc.root().fail(e);
  return c;
}

}  // namespace gpgstack::config
