#include "gpgstack/config/node.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <unordered_map>

namespace gpgstack::config {

namespace {

int line_of(const YAML::Node& node, int fallback) {
  return node.IsDefined() && node.Mark().line >= 0 ? node.Mark().line + 1 : fallback;
}

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The whole of `text` as a double, or nothing (trailing characters, empty, range).
std::optional<double> parse_double(const std::string& text) {
  if (text.empty()) return std::nullopt;
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (end != begin + text.size() || errno == ERANGE) return std::nullopt;
  return v;
}

// Levenshtein distance, for spotting a misspelt key.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

Node::Node(YAML::Node node, std::shared_ptr<const std::string> origin, std::string key, int line)
    : node_(std::move(node)),
      origin_(std::move(origin)),
      key_(std::move(key)),
      line_(line_of(node_, line)) {}

void Node::fail(std::string_view reason) const {
  std::string msg = *origin_ + ":" + std::to_string(line_) + ": ";
  msg += key_.empty() ? std::string("(top level)") : key_;
  msg += ": ";
  msg += reason;
  throw ConfigError(msg);
}

bool Node::is_quoted() const { return node_.IsScalar() && node_.Tag() == "!"; }

bool Node::is_number() const {
  return node_.IsScalar() && !is_quoted() && parse_double(node_.Scalar()).has_value();
}

std::string Node::text() const {
  if (!node_.IsScalar()) fail("expected a single value");
  return node_.Scalar();
}

double Node::number() const {
  if (!node_.IsScalar()) fail("expected a number");
  if (is_quoted()) fail("expected a number, got the string \"" + node_.Scalar() + "\"");
  const std::optional<double> v = parse_double(node_.Scalar());
  if (!v) fail("expected a number, got '" + node_.Scalar() + "'");
  if (!std::isfinite(*v)) fail("must be finite");
  return *v;
}

double Node::number_in(double lo, double hi) const {
  const double v = number();
  if (v < lo || v > hi)
    fail(node_.Scalar() + " is out of range [" + format_number(lo) + ", " + format_number(hi) +
         "]");
  return v;
}

std::int64_t Node::integer_in(std::int64_t lo, std::int64_t hi) const {
  if (!node_.IsScalar() || is_quoted()) fail("expected an integer");
  const std::string& s = node_.Scalar();
  std::int64_t value = 0;
  const char* first = s.c_str() + (s.size() > 1 && s[0] == '+' ? 1 : 0);
  const auto [end, ec] = std::from_chars(first, s.c_str() + s.size(), value);
  const auto out_of_range = [&] {
    fail(s + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  };
  if (ec == std::errc() && end == s.c_str() + s.size()) {
    if (value < lo || value > hi) out_of_range();
    return value;
  }
  // Not an integer literal: a number in float notation is accepted only when its
  // value is an integer, and it is range-checked before it is converted.
  const std::optional<double> d = parse_double(s);
  if (!d || !std::isfinite(*d)) fail("expected an integer, got '" + s + "'");
  if (*d != std::floor(*d)) fail(s + " is not an integer");
  if (*d < static_cast<double>(lo) || *d > static_cast<double>(hi)) out_of_range();
  return static_cast<std::int64_t>(*d);
}

bool Node::boolean() const {
  if (node_.IsScalar() && !is_quoted()) {
    std::string s = node_.Scalar();
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    if (s == "true") return true;
    if (s == "false") return false;
  }
  fail("expected true or false");
}

std::vector<Node> Node::items(std::size_t min_count, std::size_t max_count) const {
  if (!node_.IsSequence()) fail("expected a list");
  const std::size_t n = node_.size();
  if (n < min_count || n > max_count) {
    std::string want = min_count == max_count
                           ? std::to_string(min_count)
                           : (max_count == static_cast<std::size_t>(-1)
                                  ? "at least " + std::to_string(min_count)
                                  : std::to_string(min_count) + " to " + std::to_string(max_count));
    fail("expected a list of " + want + " entries, got " + std::to_string(n));
  }
  std::vector<Node> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    out.emplace_back(node_[i], origin_, key_ + "[" + std::to_string(i) + "]", line_);
  return out;
}

std::vector<double> Node::numbers(std::size_t count) const {
  std::vector<double> out;
  for (const Node& item : items(count, count)) out.push_back(item.number());
  return out;
}

Map Node::map() const { return Map(*this); }

Map::Map(const Node& node) : node_(node) {
  if (!node.is_map()) node.fail("expected a mapping of keys to values");
  const YAML::Node& yaml = node.node_;
  // The line of each key so far, hashed: looking each key up among the earlier
  // ones made a 1 MB file of distinct keys take 40 s to refuse (quadratic).
  std::unordered_map<std::string, int> first_line;
  for (auto it = yaml.begin(); it != yaml.end(); ++it) {
    const int key_line = line_of(it->first, node.line());
    if (!it->first.IsScalar())
      Node(it->first, node.origin_, node.key_, key_line).fail("keys must be names");
    const std::string name = it->first.Scalar();
    if (const auto [first, added] = first_line.emplace(name, key_line); !added)
      Node(it->first, node.origin_, child_key(name), key_line)
          .fail("given twice (first at line " + std::to_string(first->second) + ")");
    entries_.push_back({name, Node(it->second, node.origin_, child_key(name), key_line), key_line});
  }
}

std::string Map::child_key(std::string_view key) const {
  return node_.key().empty() ? std::string(key) : node_.key() + "." + std::string(key);
}

const Map::Entry* Map::find(std::string_view key) const {
  for (const Entry& e : entries_)
    if (e.name == key) return &e;
  return nullptr;
}

std::optional<Node> Map::optional(std::string_view key) {
  if (std::find(asked_.begin(), asked_.end(), key) == asked_.end()) asked_.emplace_back(key);
  const Entry* e = find(key);
  if (e == nullptr || e->value.is_null()) return std::nullopt;
  return e->value;
}

Node Map::required(std::string_view key) {
  std::optional<Node> n = optional(key);
  if (n) return *n;
  // A key that is missing is often there, misspelt: point at it.
  for (const Entry& e : entries_)
    if (std::find(asked_.begin(), asked_.end(), e.name) == asked_.end() &&
        edit_distance(e.name, key) <= 2)
      Node(YAML::Node(), node_.origin_, child_key(key), e.key_line)
          .fail("missing ('" + e.name + "' on this line looks like a misspelling of it)");
  Node(YAML::Node(), node_.origin_, child_key(key), node_.line()).fail("missing");
}

std::vector<std::pair<std::string, Node>> Map::entries() {
  all_read_ = true;
  std::vector<std::pair<std::string, Node>> out;
  for (const Entry& e : entries_) out.emplace_back(e.name, e.value);
  return out;
}

void Map::finish() const {
  if (all_read_) return;
  for (const Entry& e : entries_) {
    if (std::find(asked_.begin(), asked_.end(), e.name) != asked_.end()) continue;
    std::string expected;
    for (const std::string& name : asked_) {
      if (!expected.empty()) expected += ", ";
      expected += name;
    }
    Node(YAML::Node(), node_.origin_, child_key(e.name), e.key_line)
        .fail("unknown key (expected " + (expected.empty() ? std::string("none") : expected) + ")");
  }
}

}  // namespace gpgstack::config
