#pragma once
// The command-line overrides of a service's declared parameters
// (config::ParameterTable): one option per key (--key, '-' for '_'), its help the
// declaration's meaning and what it takes, and its value read by the rules of the
// config file, so that the command line takes exactly what the file does.
//
//   ParameterOptions<PlannerConfig> overrides(app, planner_parameters());
//   CLI11_PARSE(app, argc, argv);
//   overrides.apply(config);  // after the file: the command line wins
#include "gpgstack/config/parameter_table.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gpgstack::service {

template <class Config>
class ParameterOptions {
 public:
  ParameterOptions(CLI::App& app, const config::ParameterTable<Config>& table)
      : table_(table), values_(table.parameters().size()) {
    for (std::size_t i = 0; i < values_.size(); ++i) {
      const config::Parameter<Config>& p = table.parameters()[i];
      app.add_option(p.option(), values_[i], p.doc + " (" + p.type + "; file key " + p.key + ")");
    }
  }
  ParameterOptions(const ParameterOptions&) = delete;
  ParameterOptions& operator=(const ParameterOptions&) = delete;

  /// Writes every option given into `c`. Throws config::ConfigError naming the
  /// option and what is wrong with its value.
  void apply(Config& c) const {
    for (std::size_t i = 0; i < values_.size(); ++i) {
      if (!values_[i]) continue;
      const config::Parameter<Config>& p = table_.parameters()[i];
      table_.read_text(p, *values_[i], c, p.option());
    }
  }
  /// Whether the option of `key` was given.
  bool given(std::string_view key) const {
    for (std::size_t i = 0; i < values_.size(); ++i)
      if (table_.parameters()[i].key == key) return values_[i].has_value();
    return false;
  }

 private:
  const config::ParameterTable<Config>& table_;
  std::vector<std::optional<std::string>> values_;  // per parameter, when given
};

/// `text` as comment lines of at most `width` characters ("# …").
inline std::string comment_lines(std::string_view text, std::size_t width = 88) {
  std::string out, line;
  const auto flush = [&] {
    out += "#" + (line.empty() ? std::string() : " " + line) + "\n";
    line.clear();
  };
  for (std::size_t at = 0; at <= text.size();) {
    const std::size_t end = std::min(text.find_first_of(" \n", at), text.size());
    const std::string_view word = text.substr(at, end - at);
    if (!word.empty() && !line.empty() && line.size() + 1 + word.size() + 2 > width) flush();
    if (!word.empty()) line += (line.empty() ? "" : " ") + std::string(word);
    if (end < text.size() && text[end] == '\n') flush();
    at = end + 1;
  }
  if (!line.empty()) flush();
  return out;
}

/// The parameters with their values in `defaults`: the service's config file
/// ("yaml": `header` as comment lines, then each key under its meaning) or the
/// table of services/README.md ("markdown"). What --print-parameters prints.
template <class Config>
std::string parameters_text(const config::ParameterTable<Config>& table, const Config& defaults,
                            std::string_view format, std::string_view header) {
  if (format == "markdown") return table.markdown(defaults);
  std::string out = comment_lines(header);
  for (const config::Parameter<Config>& p : table.parameters())
    out +=
        "\n" + comment_lines(p.doc + " (" + p.type + ")") + p.key + ": " + p.value(defaults) + "\n";
  return out;
}

/// --print-parameters yaml|markdown: print parameters_text() and exit.
inline void add_print_parameters_option(CLI::App& app, std::optional<std::string>& format) {
  app.add_option("--print-parameters", format,
                 "print the parameters as the config file (yaml) or as services/README.md's "
                 "table (markdown), and exit")
      ->check(CLI::IsMember({"yaml", "markdown"}));
}

}  // namespace gpgstack::service
