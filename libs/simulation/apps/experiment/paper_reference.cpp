#include "paper_reference.hpp"

#include "gpgstack/config/node.hpp"

namespace gpgstack::experiment {

const PaperCase* PaperReference::find(const std::string& human, const std::string& belief) const {
  const auto it = cases.find({human, belief});
  return it == cases.end() ? nullptr : &it->second;
}

namespace {

using config::Map;
using config::Node;

// A mapping of exactly these numbers, read into the members in order.
void numbers(const Node& n, std::initializer_list<std::pair<const char*, double*>> fields) {
  Map m = n.map();
  for (const auto& [key, out] : fields) *out = m.required(key).number();
  m.finish();
}

PaperCase read_case(const Node& n, std::string& human, std::string& belief) {
  Map m = n.map();
  human = m.required("human").text();
  belief = m.required("belief").text();
  PaperCase p;
  numbers(m.required("potential"),
          {{"fixed", &p.potential_fixed}, {"learning", &p.potential_learning}});
  numbers(m.required("violation"),
          {{"fixed", &p.violation_fixed}, {"learning", &p.violation_learning}});
  numbers(m.required("learning_timing"), {{"gpg_max", &p.gpg_max},
                                          {"gpg_mean", &p.gpg_mean},
                                          {"update_max", &p.update_max},
                                          {"update_mean", &p.update_mean}});
  m.finish();
  return p;
}

}  // namespace

PaperReference load_paper_reference(const std::string& path) {
  const config::Document doc = config::Document::load(path);
  Map root = doc.root().map();
  PaperReference out;
  out.source = root.required("source").text();
  for (const Node& c : root.required("cases").items(1)) {
    std::string human, belief;
    const PaperCase p = read_case(c, human, belief);
    if (!out.cases.emplace(std::pair{human, belief}, p).second)
      c.fail("a second case for human " + human + ", belief " + belief);
  }
  root.finish();
  return out;
}

}  // namespace gpgstack::experiment
