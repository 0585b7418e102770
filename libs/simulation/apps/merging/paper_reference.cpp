#include "paper_reference.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <initializer_list>
#include <string_view>

namespace gpgstack::merging {

const PaperCase* PaperReference::find(const std::string& human, const std::string& belief) const {
  const auto it = cases.find({human, belief});
  return it == cases.end() ? nullptr : &it->second;
}

namespace {

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& key,
                         const std::string& reason) const {
    const int line = at.Mark().line >= 0 ? at.Mark().line + 1 : 0;
    throw PaperReferenceError(file_ + ":" + std::to_string(line) + ": " + key + ": " + reason);
  }

  // A map with exactly these keys.
  void map_with(const YAML::Node& n, const std::string& key,
                std::initializer_list<std::string_view> keys) const {
    if (!n.IsMap()) fail(n, key, "expected a map");
    for (const auto& entry : n) {
      const std::string k = entry.first.as<std::string>();
      bool known = false;
      for (std::string_view allowed : keys) known = known || k == allowed;
      if (!known) fail(entry.first, prefixed(key, k), "unknown key");
    }
    for (std::string_view k : keys)
      if (!n[std::string(k)].IsDefined()) fail(n, prefixed(key, std::string(k)), "missing");
  }

  double number(const YAML::Node& parent, const std::string& parent_key,
                const std::string& k) const {
    const YAML::Node n = parent[k];
    const std::string key = prefixed(parent_key, k);
    double v = 0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v)) fail(n, key, "expected a number");
    if (!std::isfinite(v)) fail(n, key, "must be finite");
    return v;
  }

  std::string text(const YAML::Node& parent, const std::string& parent_key,
                   const std::string& k) const {
    const YAML::Node n = parent[k];
    if (!n.IsScalar()) fail(n, prefixed(parent_key, k), "expected a string");
    return n.as<std::string>();
  }

 private:
  static std::string prefixed(const std::string& parent, const std::string& key) {
    return parent.empty() ? key : parent + "." + key;
  }
  std::string file_;
};

}  // namespace

PaperReference load_paper_reference(const std::string& path) {
  const Reader r(path);
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw PaperReferenceError(path + ": cannot be read");
  } catch (const YAML::Exception& e) {
    throw PaperReferenceError(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  r.map_with(root, "", {"source", "cases"});
  PaperReference out;
  out.source = r.text(root, "", "source");
  const YAML::Node cases = root["cases"];
  if (!cases.IsSequence() || cases.size() == 0) r.fail(cases, "cases", "expected a non-empty list");
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const YAML::Node c = cases[i];
    const std::string key = "cases[" + std::to_string(i) + "]";
    r.map_with(c, key, {"human", "belief", "potential", "violation", "learning_timing"});
    r.map_with(c["potential"], key + ".potential", {"fixed", "learning"});
    r.map_with(c["violation"], key + ".violation", {"fixed", "learning"});
    r.map_with(c["learning_timing"], key + ".learning_timing",
               {"gpg_max", "gpg_mean", "update_max", "update_mean"});
    PaperCase p;
    p.potential_fixed = r.number(c["potential"], key + ".potential", "fixed");
    p.potential_learning = r.number(c["potential"], key + ".potential", "learning");
    p.violation_fixed = r.number(c["violation"], key + ".violation", "fixed");
    p.violation_learning = r.number(c["violation"], key + ".violation", "learning");
    const YAML::Node t = c["learning_timing"];
    const std::string tk = key + ".learning_timing";
    p.gpg_max = r.number(t, tk, "gpg_max");
    p.gpg_mean = r.number(t, tk, "gpg_mean");
    p.update_max = r.number(t, tk, "update_max");
    p.update_mean = r.number(t, tk, "update_mean");
    const std::string human = r.text(c, key, "human"), belief = r.text(c, key, "belief");
    if (!out.cases.emplace(std::pair{human, belief}, p).second)
      r.fail(c, key, "a second case for human " + human + ", belief " + belief);
  }
  return out;
}

}  // namespace gpgstack::merging
