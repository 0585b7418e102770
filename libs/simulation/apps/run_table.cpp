// gpgstack-run-table: the closed-loop result table of runs made by the services
// (each a result file written by gpgstack-perception-replay --result), in the
// layout of gpgstack-experiment's table and next to the paper's values.
//
//   gpgstack-run-table --paper config/scenarios/merging.paper.yaml run/*/result.yaml
#include "experiment/paper_reference.hpp"

#include "gpgstack/config/node.hpp"
#include "gpgstack/simulation/progress.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

using namespace gpgstack;

namespace {

// One autonomous car's progress (the result file's progress list).
struct CarProgress {
  std::string vehicle;
  bool goal = false, completed = false;
  int completed_step = -1;
  double distance = 0, slow_seconds = 0;
};

struct RunResult {
  std::vector<CarProgress> progress;  ///< results written before it was recorded have none
  std::string scenario, human, belief;
  bool learning = false;
  int steps = 0;
  double potential = 0, potential_once = 0, violation = 0;
  std::optional<double> min_distance;  ///< results written before it was recorded have none
  long fallback_plans = 0, applied_plan = 0, applied_shifted = 0, applied_stop = 0,
       applied_fallback_plan = 0, lockstep_timeouts = 0;
};

RunResult read_result(const std::string& path) {
  const config::Document doc = config::Document::load(path);
  config::Map m = doc.root().map();
  RunResult r;
  r.scenario = m.required("scenario").text();
  r.human = m.required("human").text();
  r.belief = m.required("belief").text();
  r.learning = m.required("learning").boolean();
  r.steps = m.required("steps").int_in(0, 1000000);
  r.potential = m.required("potential_shared_per_player").number();
  r.potential_once = m.required("potential_shared_once").number();
  r.violation = m.required("max_violation").number();
  if (auto v = m.optional("min_distance")) r.min_distance = v->number();
  r.fallback_plans = m.required("plans_received_fallback").int_in(0, 1000000);
  r.applied_plan = m.required("applied_from_plan").int_in(0, 1000000);
  r.applied_shifted = m.required("applied_from_shifted_plan").int_in(0, 1000000);
  r.applied_stop = m.required("applied_safe_stop").int_in(0, 1000000);
  r.applied_fallback_plan = m.required("applied_from_fallback_plan").int_in(0, 1000000);
  r.lockstep_timeouts = m.required("lockstep_timeouts").int_in(0, 1000000);
  if (auto list = m.optional("progress"))
    for (const config::Node& item : list->items()) {
      config::Map c = item.map();
      CarProgress p;
      p.vehicle = c.required("vehicle").text();
      p.goal = c.required("goal").boolean();
      p.completed = c.required("completed").boolean();
      p.completed_step = c.required("completed_step").int_in(-1, 1000000);
      p.distance = c.required("distance").number();
      p.slow_seconds = c.required("slow_seconds").number();
      c.finish();
      r.progress.push_back(p);
    }
  m.finish();
  return r;
}

double ratio(double ours, double paper) { return paper != 0 ? ours / paper : 0.0; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"gpgstack-run-table: the result table of runs made by the services"};
  std::string paper_path;
  std::vector<std::string> files;
  app.add_option("--paper", paper_path,
                 "the paper's reference values (none: the paper columns show '-')");
  app.add_option("results", files, "result files (gpgstack-perception-replay --result)")
      ->required()
      ->check(CLI::ExistingFile);
  CLI11_PARSE(app, argc, argv);
  try {
    const experiment::PaperReference paper = paper_path.empty()
                                                 ? experiment::PaperReference{}
                                                 : experiment::load_paper_reference(paper_path);
    std::map<std::tuple<std::string, std::string, bool>, RunResult> runs;
    std::vector<std::pair<std::string, std::string>> order;
    std::set<std::pair<std::string, std::string>> seen;
    for (const std::string& f : files) {
      RunResult r = read_result(f);
      if (seen.insert({r.human, r.belief}).second) order.emplace_back(r.human, r.belief);
      runs[{r.human, r.belief, r.learning}] = r;
    }
    const int steps = runs.begin()->second.steps;
    // Arrival first: a potential or a distance says nothing of a car that never
    // did what it is in the scene for.
    bool any_progress = false;
    for (const auto& [key, r] : runs) any_progress |= !r.progress.empty();
    if (any_progress) {
      std::printf(
          "\nProgress across the services: did each autonomous car do what it is in the scene "
          "for (its goal), at which step, how far it drove and how long it stood (below 0.5 "
          "m/s)\n");
      for (const auto& [h, b] : order)
        for (const bool learning : {false, true}) {
          const auto r = runs.find({h, b, learning});
          if (r == runs.end()) continue;
          for (const CarProgress& p : r->second.progress)
            std::printf("%-9s %-9s %-8s | %-8s %-14s | %6.1f m driven, %4.1f s standing\n",
                        h.c_str(), b.c_str(), learning ? "learning" : "fixed", p.vehicle.c_str(),
                        simulation::goal_verdict(p.goal, p.completed, p.completed_step).c_str(),
                        p.distance, p.slow_seconds);
        }
    }
    std::printf(
        "\nClosed-loop potential (Σ_t of every player's stage costs, shared terms in each) "
        "and max violation, %d steps, across the services\n",
        steps);
    std::printf("%-9s %-9s | %9s %9s %6s | %9s %9s %6s | %9s %9s | %9s %9s\n", "human", "belief",
                "P fixed", "paper", "ratio", "P learn", "paper", "ratio", "viol fix", "paper",
                "viol lrn", "paper");
    long fallbacks = 0, fallback_plans = 0, timeouts = 0;
    for (const auto& [h, b] : order) {
      const experiment::PaperCase* p = paper.find(h, b);
      const auto f = runs.find({h, b, false});
      const auto l = runs.find({h, b, true});
      const RunResult* rf = f == runs.end() ? nullptr : &f->second;
      const RunResult* rl = l == runs.end() ? nullptr : &l->second;
      const experiment::PaperCase none;
      const experiment::PaperCase& pc = p ? *p : none;
      std::printf("%-9s %-9s |", h.c_str(), b.c_str());
      for (const auto& [r, paper_value] :
           {std::pair{rf, pc.potential_fixed}, {rl, pc.potential_learning}}) {
        if (!p) {
          if (r) {
            std::printf(" %9.4f %9s %6s |", r->potential, "-", "-");
          } else {
            std::printf(" %9s %9s %6s |", "-", "-", "-");
          }
        } else if (r) {
          std::printf(" %9.4f %9.4f %6.3f |", r->potential, paper_value,
                      ratio(r->potential, paper_value));
        } else {
          std::printf(" %9s %9.4f %6s |", "-", paper_value, "-");
        }
      }
      for (const auto& [r, paper_value] :
           {std::pair{rf, pc.violation_fixed}, {rl, pc.violation_learning}}) {
        if (!p) {
          if (r) {
            std::printf(" %9.2e %9s |", r->violation, "-");
          } else {
            std::printf(" %9s %9s |", "-", "-");
          }
        } else if (r) {
          std::printf(" %9.2e %9.2e |", r->violation, paper_value);
        } else {
          std::printf(" %9s %9.2e |", "-", paper_value);
        }
      }
      std::printf("\n");
      for (const RunResult* r : {rf, rl})
        if (r) {
          // The car's own (a stage of its last plan, braking) and the planner's
          // fallback plans as applied: before, the latter were counted as plans.
          fallbacks += r->applied_shifted + r->applied_stop + r->applied_fallback_plan;
          fallback_plans += r->fallback_plans;
          timeouts += r->lockstep_timeouts;
        }
    }
    std::printf(
        "(%zu runs; fallback plans received: %ld; inputs applied from fallbacks: %ld; lockstep "
        "timeouts: %ld)\n",
        runs.size(), fallback_plans, fallbacks, timeouts);
    std::string distances;
    for (const auto& [key, r] : runs)
      if (r.min_distance) {
        char d[96];
        std::snprintf(d, sizeof d, "%s%s/%s/%s %.3f", distances.empty() ? "" : ", ",
                      r.human.c_str(), r.belief.c_str(), r.learning ? "learning" : "fixed",
                      *r.min_distance);
        distances += d;
      }
    if (!distances.empty())
      std::printf("(smallest distance between two vehicles [m]: %s)\n", distances.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
