// gpgstack-speed-bench: the speed goals in one table. Every run is a closed loop
// run twice, once in deterministic mode (evaluation counts, the same on every
// machine, and the evaluation-cap hits) and once in realtime mode (wall times
// under the scenario's time caps, and the time-cap hits). Sections:
//   merging  the paper's scene, its eight runs (fixed and learning);
//   exact    the same eight runs with the exact collision model
//            (merging.exact.yaml: separating lines, 0.3 m margin, side guide,
//            checked plans), the model every other shipped scene uses;
//   scale    config/scenarios/queue/queue-<P>.yaml, one autonomous car and P − 1
//            humans, correct (c/c, s/s) and wrong (c/s, s/c) fixed beliefs, with
//            the per-step work of all players (the simulator solves one game each);
//            with --scale-acceptance checked the car's plans are gated, so a plan
//            the solver calls infeasible (or the check refuses) is replaced by the
//            fallback (fb); the default is the paper's protocol (every plan applied);
//   scale-exact  the same queue family with the exact model and every pair listed
//            (scenario::exact_variant), its plans checked;
//   horizon  the merging scene's learning runs c/c and c/s at N = 10, 15, 30, 60,
//            with the growth against N = 15.
// Times are milliseconds; p99 as simulation::summarize takes it.
#include "gpgstack/scenario/exact_variant.hpp"
#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/simulation/closed_loop.hpp"
#include "gpgstack/simulation/online_belief_learner.hpp"
#include "gpgstack/simulation/progress.hpp"
#include "gpgstack/simulation/sample_summary.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

using namespace gpgstack;

namespace {

struct Options {
  std::string config_dir = GPGSTACK_CONFIG_DIR;
  std::vector<std::string> sections{"merging", "exact", "scale", "scale-exact", "horizon"};
  int min_players = 2, max_players = 8;
  std::vector<int> horizons{10, 15, 30, 60};
  int steps = 0;  // 0: the scenario's
  car::PlanAcceptance scale_acceptance = car::PlanAcceptance::Always;
};

// Samples of one solver over a run, and its limit hits.
struct Series {
  std::vector<double> ms, evaluations;
  int limit_hits = 0, infeasible = 0;
  double slowest_verdict_ms = 0;  // the longest solve that ended on Infeasible
  void add(double seconds, const solver::AlmStats& stats) {
    ms.push_back(seconds * 1e3);
    evaluations.push_back(stats.inner.evaluations());
    limit_hits += solver::is_limit(stats.status);
    if (stats.status == solver::SolverStatus::Infeasible) {
      ++infeasible;
      slowest_verdict_ms = std::max(slowest_verdict_ms, seconds * 1e3);
    }
  }
};

// What one run gives: the first autonomous car's GPG and learner, and the work of
// all players per step.
struct RunFigures {
  Series gpg, learning;
  std::vector<double> all_players_ms;
  double potential = 0, violation = 0;
  int fallbacks = 0;  // the car's plans it refused (shifted or safe stop instead)
  // The car's goal (progress.hpp): "-" without one, "no" if never met, else the
  // first step at which it held. A fast solve of a car that never arrives is no win.
  std::string done = "-";
};

RunFigures run_once(const scenario::Scenario& s, const simulation::RunCase& run,
                    std::optional<car::PlanAcceptance> acceptance) {
  simulation::ClosedLoopOptions loop;
  loop.planner.solver = s.solver;
  loop.acceptance = acceptance;
  const simulation::OnlineLearners learners =
      run.learning ? simulation::make_online_learners(s) : simulation::OnlineLearners{};
  const simulation::RunResult r = simulation::run_closed_loop(s, run, loop, learners.pointers);
  const auto car = static_cast<std::size_t>(r.autonomous_players.at(0));
  RunFigures f;
  for (const simulation::StepRecord& step : r.steps) {
    f.gpg.add(step.solve_seconds[car], step.solves[car]);
    if (!step.learning_seconds.empty())
      f.learning.add(step.learning_seconds[0], step.learning_stats[0]);
    double all = 0;
    for (const double seconds : step.solve_seconds) all += seconds * 1e3;
    f.all_players_ms.push_back(all);
  }
  f.potential = r.potential_shared_per_player;
  f.violation = r.max_violation;
  const car::CarCounts& decided = r.gate_counts.at(car);
  f.fallbacks = decided.shifted + decided.safe_stops;
  for (const simulation::CarProgress& p : simulation::measure_progress(s, r))
    if (p.vehicle == r.autonomous_players.at(0) && p.has_goal)
      f.done = p.completed ? std::to_string(p.completed_step) : "no";
  return f;
}

struct Row {
  std::string section, scene, run, solver;
  int horizon = 0, players = 0;
};

void print_header() {
  std::printf(
      "%-8s %-10s %-22s %-5s %3s %2s | %8s %6s %4s %4s | %8s %8s %8s %4s %4s %7s | %9s %8s "
      "%4s %4s | %9s %8s\n",
      "section", "scene", "run", "solve", "N", "P", "ev mean", "ev max", "cap", "inf", "mean",
      "p99", "max", "cap", "inf", "inf max", "potential", "viol", "fb", "done", "all mean",
      "all max");
  // The groups under the column names.
  std::printf("%-56s| %-26s| %-49s| %-29s| %s\n", "", "deterministic mode", "realtime mode [ms]",
              "deterministic", "per step, realtime [ms]");
}

void print_row(const Row& row, const Series& det, const Series& rt, const RunFigures* run) {
  const simulation::SampleSummary evaluations = simulation::summarize(det.evaluations);
  const simulation::SampleSummary ms = simulation::summarize(rt.ms);
  std::printf(
      "%-8s %-10s %-22s %-5s %3d %2d | %8.1f %6.0f %4d %4d | %8.3f %8.3f %8.3f %4d %4d %7.2f",
      row.section.c_str(), row.scene.c_str(), row.run.c_str(), row.solver.c_str(), row.horizon,
      row.players, evaluations.mean, evaluations.max, det.limit_hits, det.infeasible, ms.mean,
      ms.p99, ms.max, rt.limit_hits, rt.infeasible, rt.slowest_verdict_ms);
  if (run != nullptr) {
    const simulation::SampleSummary all = simulation::summarize(run->all_players_ms);
    std::printf(" | %9.4f %8.2e %4d %4s | %9.3f %8.3f\n", run->potential, run->violation,
                run->fallbacks, run->done.c_str(), all.mean, all.max);
  } else {
    std::printf(" | %9s %8s %4s %4s | %9s %8s\n", "", "", "", "", "", "");
  }
  std::fflush(stdout);
}

std::string short_label(const simulation::RunCase& run) {
  auto initial = [](const std::string& b) { return b.empty() ? std::string("-") : b.substr(0, 1); };
  return initial(run.human_behaviour) + "/" + initial(run.belief) +
         (run.learning ? " learning" : " fixed");
}

// Runs `run` in both modes and prints the car's GPG row (and learner row).
void measure(const std::string& section, const std::string& scene, const scenario::Scenario& s,
             const simulation::RunCase& run, const Options& o,
             std::optional<car::PlanAcceptance> acceptance = std::nullopt) {
  scenario::Scenario det = simulation::with_limit_mode(s, solver::LimitMode::Deterministic);
  scenario::Scenario rt = simulation::with_limit_mode(s, solver::LimitMode::Realtime);
  if (o.steps > 0) det.steps = rt.steps = o.steps;
  const RunFigures d = run_once(det, run, acceptance);
  const RunFigures r = run_once(rt, run, acceptance);
  Row row;
  row.section = section;
  row.scene = scene;
  row.run = short_label(run);
  row.horizon = s.game.horizon;
  row.players = static_cast<int>(s.game.players.size());
  row.solver = "gpg";
  print_row(row, d.gpg, r.gpg, &d);
  if (run.learning) {
    row.solver = "learn";
    print_row(row, d.learning, r.learning, nullptr);
  }
}

bool wanted(const Options& o, const std::string& section) {
  return std::find(o.sections.begin(), o.sections.end(), section) != o.sections.end();
}

const std::vector<simulation::RunCase> kFixedRuns{{"courteous", "courteous", false},
                                                  {"stubborn", "stubborn", false},
                                                  {"courteous", "stubborn", false},
                                                  {"stubborn", "courteous", false}};

void run_benchmark(const Options& o) {
  std::printf(
      "gpgstack speed benchmark: ev = objective evaluations per solve, cap = solves stopped on "
      "their limit (evaluations, deterministic; time, realtime), inf = solves that reported "
      "infeasibility (inf max: the longest such solve), done = the step at which the car met its "
      "goal (no: never), fb = the car's plans replaced by a "
      "fallback "
      "(scale: gated plans), all = the work of every player's GPG in a step\n");
  print_header();
  const std::string merging_path = o.config_dir + "/scenarios/merging.yaml";
  // The eight merging runs (fixed and learning) of a scene.
  const auto eight_runs = [&](const std::string& section, const std::string& scene,
                              const scenario::Scenario& s) {
    for (const bool learning : {false, true})
      for (const simulation::RunCase& fixed : kFixedRuns)
        measure(section, scene, s, {fixed.human_behaviour, fixed.belief, learning}, o);
  };
  if (wanted(o, "merging")) eight_runs("merging", "merging", scenario::load_scenario(merging_path));
  if (wanted(o, "exact"))
    eight_runs("exact", "merg.exact",
               scenario::load_scenario(o.config_dir + "/scenarios/merging.exact.yaml"));
  // The queue family, as written (product form) or with the exact model.
  const auto queue_family = [&](const std::string& section, bool exact,
                                std::optional<car::PlanAcceptance> acceptance) {
    for (int players = o.min_players; players <= o.max_players; ++players) {
      const std::string name = "queue-" + std::to_string(players);
      scenario::Scenario s =
          scenario::load_scenario(o.config_dir + "/scenarios/queue/" + name + ".yaml");
      if (exact) s = scenario::exact_variant(std::move(s));
      for (const simulation::RunCase& run : kFixedRuns)
        measure(section, name, s, run, o, acceptance);
    }
  };
  if (wanted(o, "scale")) queue_family("scale", false, o.scale_acceptance);
  if (wanted(o, "scale-exact")) queue_family("sc-exact", true, std::nullopt);
  if (wanted(o, "horizon")) {
    for (const int horizon : o.horizons) {
      scenario::Scenario s = scenario::load_scenario(merging_path);
      s.game.horizon = horizon;
      for (const char* belief : {"courteous", "stubborn"})
        measure("horizon", "merging", s, {"courteous", belief, true}, o);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "gpgstack speed benchmark: GPG and learner solve times and work per step, "
      "deterministic and realtime, for the merging runs, the queue scale family and "
      "horizons"};
  app.add_option("--config-dir", o.config_dir, "the project's config/ directory")
      ->check(CLI::ExistingDirectory);
  app.add_option("--sections", o.sections,
                 "which sections: merging, exact, scale, scale-exact, horizon")
      ->check(CLI::IsMember({"merging", "exact", "scale", "scale-exact", "horizon"}));
  app.add_option("--min-players", o.min_players, "scale: smallest queue scene (players)")
      ->check(CLI::Range(2, 8));
  app.add_option("--max-players", o.max_players, "scale: largest queue scene (players)")
      ->check(CLI::Range(2, 8));
  app.add_option("--horizons", o.horizons, "horizon: the horizons N to measure")
      ->check(CLI::Range(2, 100));
  app.add_option("--scale-acceptance", o.scale_acceptance,
                 "scale: which plans the car applies: always (the paper's protocol, default) or "
                 "checked (gated: refused plans replaced by the fallback)")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, car::PlanAcceptance>{{"always", car::PlanAcceptance::Always},
                                                     {"checked", car::PlanAcceptance::Checked}},
          CLI::ignore_case));
  app.add_option("--steps", o.steps, "closed-loop steps per run (default: the scenario's)")
      ->check(CLI::Range(1, 1000));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (o.min_players > o.max_players) {
    std::fprintf(stderr, "error: --min-players %d is above --max-players %d\n", o.min_players,
                 o.max_players);
    return 2;
  }
  try {
    run_benchmark(o);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
