#pragma once
// Strict reading of YAML config files, one set of rules for every reader of the
// project (scenarios, DDS configs, service parameters, reference data):
// - a mapping refuses keys its reader never asked for and keys given twice;
// - integers are integers (2.5 is refused, never truncated) and are range-checked
//   before any conversion (1e12 is "out of range", never wrapped);
// - numbers are finite, booleans are true or false, quoted scalars are strings;
// - every error names the file, the line and the dotted key: "f.yaml:12: solver.inner.lbfgs_memory: ...".
#include "gpgstack/config/config_error.hpp"
#include "gpgstack/names/name_table.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace gpgstack::config {

class Map;

/// One value of a config document, with where it came from.
class Node {
 public:
  Node(YAML::Node node, std::shared_ptr<const std::string> origin, std::string key, int line);

  /// The dotted path of this value, e.g. "vehicles[1].shape.lr".
  const std::string& key() const { return key_; }
  /// 1-based line of the value in its file; 0 when unknown.
  int line() const { return line_; }
  const std::string& origin() const { return *origin_; }

  /// Throws ConfigError "<origin>:<line>: <key>: <reason>".
  [[noreturn]] void fail(std::string_view reason) const;

  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  bool is_null() const { return node_.IsNull(); }
  /// Whether the scalar was written in quotes (then it is a string, never a number).
  bool is_quoted() const;
  /// Whether the value is an unquoted scalar that reads as a number.
  bool is_number() const;

  /// A finite number.
  double number() const;
  /// A finite number in [lo, hi].
  double number_in(double lo, double hi) const;
  /// An integer in [lo, hi]; integral values in float notation (1e3) are accepted.
  std::int64_t integer_in(std::int64_t lo, std::int64_t hi) const;
  int int_in(int lo, int hi) const { return static_cast<int>(integer_in(lo, hi)); }
  bool boolean() const;
  /// A scalar as text (numbers too, as written).
  std::string text() const;
  /// A scalar that must be one of the table's names.
  template <class Enum, std::size_t N>
  Enum choice(const names::NameTable<Enum, N>& table) const {
    const std::string name = text();
    if (const std::optional<Enum> v = table.parse(name)) return *v;
    fail("'" + name + "' is not one of " + table.alternatives());
  }

  /// The elements of a sequence, keyed "<key>[i]". min/max bound the length.
  std::vector<Node> items(std::size_t min_count = 0,
                          std::size_t max_count = static_cast<std::size_t>(-1)) const;
  /// A sequence of exactly `count` finite numbers.
  std::vector<double> numbers(std::size_t count) const;
  /// A mapping, read strictly (see Map).
  Map map() const;

 private:
  friend class Map;
  YAML::Node node_;
  std::shared_ptr<const std::string> origin_;
  std::string key_;
  int line_ = 0;
};

/// A mapping whose reader names the keys it reads: `finish()` refuses any key that
/// was never asked for (a typo such as `horzion`), listing the keys it expected.
/// Keys given twice are refused when the Map is made.
class Map {
 public:
  explicit Map(const Node& node);

  const Node& node() const { return node_; }
  /// The value of `key`; fails at the mapping's line when it is missing.
  Node required(std::string_view key);
  /// The value of `key`, or nothing when absent (an explicit `null` counts as absent).
  std::optional<Node> optional(std::string_view key);
  /// Every entry, for mappings whose keys are data (e.g. parameter names): all keys
  /// count as read. Keys are scalars, in file order.
  std::vector<std::pair<std::string, Node>> entries();
  /// Fails on the first key that no required/optional call asked for.
  void finish() const;

 private:
  struct Entry {
    std::string name;
    Node value;
    int key_line;
  };
  const Entry* find(std::string_view key) const;
  std::string child_key(std::string_view key) const;

  Node node_;
  std::vector<Entry> entries_;
  std::vector<std::string> asked_;
  bool all_read_ = false;
};

/// A parsed config document.
class Document {
 public:
  /// The largest config file read (files are data, not streams: /dev/zero or a
  /// mistaken log file must not be read into memory whole).
  static constexpr std::size_t kDefaultMaxBytes = 1u << 20;

  /// Parses YAML text; `origin` names it in errors (a file name).
  static Document parse(std::string_view text, std::string origin);
  /// Reads and parses a file of at most max_bytes.
  static Document load(const std::string& path, std::size_t max_bytes = kDefaultMaxBytes);

  /// The top-level value (key "", shown as "(top level)" in errors).
  Node root() const;
  const std::string& origin() const { return *origin_; }

 private:
  Document(YAML::Node root, std::shared_ptr<const std::string> origin)
      : root_(std::move(root)), origin_(std::move(origin)) {}
  YAML::Node root_;
  std::shared_ptr<const std::string> origin_;
};

/// The text of a file, refused (ConfigError "<path>:0: (file): ...") when it cannot
/// be read or is longer than max_bytes. Reads at most max_bytes + 1 bytes.
std::string read_text_file(const std::string& path, std::size_t max_bytes);

}  // namespace gpgstack::config
