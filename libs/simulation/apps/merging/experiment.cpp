#include "experiment.hpp"

#include "gpgstack/config/config_error.hpp"

#include "gpgstack/simulation/online_belief_learner.hpp"
#include "gpgstack/simulation/svg_figures.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numeric>
#include <set>
#include <sstream>

namespace gpgstack::merging {

namespace {

// The names of a table's entries, for CLI::IsMember; `except` are left out.
template <class Enum, std::size_t N>
std::vector<std::string> names_of(const names::NameTable<Enum, N>& table,
                                  std::initializer_list<Enum> except = {}) {
  std::vector<std::string> out;
  for (const auto& [value, name] : table.entries)
    if (std::find(except.begin(), except.end(), value) == except.end()) out.emplace_back(name);
  return out;
}

// The human and belief pairs of the paper's figures: all eight runs.
const std::vector<std::string> kFigureBehaviours{"courteous", "stubborn"};

Summary summarize(std::vector<double> v) {
  Summary s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.max = v.back();
  s.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  s.p99 = v[std::min(v.size() - 1, static_cast<std::size_t>(0.99 * static_cast<double>(v.size())))];
  return s;
}

bool stopped_on_limit(solver::SolverStatus s) {
  return s == solver::SolverStatus::TimeLimit || s == solver::SolverStatus::EvaluationLimit;
}

double ratio(double ours, double paper) { return paper != 0 ? ours / paper : 0.0; }

std::string limit_text(int limit) {
  return limit == std::numeric_limits<int>::max() ? "unlimited" : std::to_string(limit);
}

std::string seconds_text(solver::Seconds t) {
  if (std::isinf(t.count())) return "none";
  std::ostringstream o;
  o << t.count() << " s";
  return o.str();
}

// "time cap 0.1 s (inner 0.1 s), evaluations 6000 (inner unlimited), iterations 25 x 500"
std::string describe_limits(const solver::AlmSolver::Options& o) {
  return "time cap " + seconds_text(o.max_time) + " (inner " + seconds_text(o.inner.max_time) +
         "), evaluations " + limit_text(o.max_evaluations) + " (inner " +
         limit_text(o.inner.max_evaluations) + "), iterations " + std::to_string(o.max_iterations) +
         " x " + std::to_string(o.inner.max_iterations);
}

const Outcome& outcome(const Outcomes& outcomes, const std::string& h, const std::string& b,
                       bool learning) {
  return outcomes.at({h, b, learning});
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
  std::fprintf(stderr, "wrote %s\n", path.c_str());
}

// Without --scenario: the repository's file from a checkout's top folder, else the
// one installed beside the tool (<prefix>/bin/../share/gpgstack/config/...).
std::string default_scenario_path(const std::string& in_checkout) {
  namespace fs = std::filesystem;
  if (fs::exists(in_checkout)) return in_checkout;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return in_checkout;
  const fs::path installed =
      exe.parent_path().parent_path() / "share/gpgstack/config/scenarios/merging.yaml";
  return fs::exists(installed) ? installed.string() : in_checkout;
}

}  // namespace

std::optional<int> parse_options(int argc, char** argv, ExperimentOptions& o) {
  CLI::App app{"gpgstack merging experiment: the paper's closed-loop runs in one process"};
  std::string direction, learning_direction, stop_criterion, limits(solver::to_string(o.limits));
  app.add_option("-s,--scenario", o.scenario_path, "scenario file")->check(CLI::ExistingFile);
  app.add_option(
      "--paper", o.paper_path,
      "the paper's reference values (default: <scenario>.paper.yaml beside the scenario)");
  app.add_option("--human", o.humans, "true behaviour(s) of the human (default: both)");
  app.add_option("--belief", o.beliefs, "initial belief(s) of the autonomous car (default: both)");
  app.add_option("--limits", limits,
                 "what stops an unconverged solve: deterministic (iteration and evaluation limits "
                 "only, the same table however fast or loaded the machine; default) or realtime "
                 "(also the file's wall-clock caps)")
      ->check(CLI::IsMember(names_of(solver::kLimitModeNames)));
  app.add_flag("-q,--quiet", o.quiet, "no per-run progress");
  app.add_flag("--warm-start-multipliers", o.warm_start_multipliers,
               "keep the GPG's ALM multipliers between steps (the paper resets them)");
  app.add_flag("--warm-start-penalties", o.warm_start_penalties,
               "keep the GPG's penalties between steps (the paper resets them)");
  app.add_option(
      "--figures", o.figures_dir,
      "write the paper's Figures 3-5 as SVG files into this directory (all 8 runs needed)");
  app.add_flag(
      "--fit-bound-multipliers", o.fit_bound_multipliers,
      "start the learner's bound multipliers where they explain saturated inputs (paper: 0)");
  app.add_flag(
      "--rescale-lbfgs", o.rescale_lbfgs,
      "GPG and learner: rescale the L-BFGS pairs when the step size changes (paper: flush)");
  // The GPG provides no curvature products, so its direction cannot be gauss_newton_cg.
  app.add_option("--direction", direction, "override the GPG's inner direction")
      ->check(CLI::IsMember(names_of(solver::kDirectionNames, {solver::Direction::GaussNewtonCg})));
  app.add_option("--learning-direction", learning_direction,
                 "override the learner's inner direction (gauss_newton_cg: CG on the Gauss-Newton "
                 "model of the KKT residual)")
      ->check(CLI::IsMember(names_of(solver::kDirectionNames)));
  app.add_option("--stop-criterion", stop_criterion, "override the GPG's inner stop criterion")
      ->check(CLI::IsMember(names_of(solver::kStopCriterionNames)));
  std::string acceptance;
  app.add_option("--plan-acceptance", acceptance,
                 "which plans the autonomous car applies: always (the paper's protocol; default "
                 "with the product-form model) or checked (converged or stopped on a limit, and "
                 "passing the independent check at the margin; default with the exact model)")
      ->check(CLI::IsMember(names_of(simulation::kPlanAcceptanceNames)));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  // The checks above admit only table names, so every parse succeeds.
  o.limits = *solver::parse_limit_mode(limits);
  if (!acceptance.empty()) o.acceptance = simulation::kPlanAcceptanceNames.parse(acceptance);
  if (!direction.empty()) o.direction = solver::parse_direction(direction);
  if (!learning_direction.empty())
    o.learning_direction = solver::parse_direction(learning_direction);
  if (!stop_criterion.empty()) o.stop_criterion = solver::parse_stop_criterion(stop_criterion);
  if (app.count("--scenario") == 0) o.scenario_path = default_scenario_path(o.scenario_path);
  return std::nullopt;
}

Inputs load_inputs(const ExperimentOptions& o) {
  Inputs in;
  try {
    in.scenario = scenario::load_scenario(o.scenario_path);
  } catch (const std::exception& e) {
    throw UsageError(e.what());
  }
  in.paper_path = o.paper_path;
  if (in.paper_path.empty()) {
    std::filesystem::path p(o.scenario_path);
    in.paper_path = (p.parent_path() / (p.stem().string() + ".paper.yaml")).string();
  }
  try {
    in.paper = load_paper_reference(in.paper_path);
  } catch (const config::ConfigError& e) {
    throw UsageError(std::string(e.what()) + " (the paper's values; choose the file with --paper)");
  }
  return in;
}

void validate(const ExperimentOptions& o, const Inputs& in) {
  const scenario::Scenario& s = in.scenario;
  std::set<std::string> behaviours;  // of the human vehicles
  for (const scenario::Behaviour& b : s.behaviours)
    if (s.game.vehicles[static_cast<std::size_t>(b.vehicle)].role == game::VehicleRole::Human)
      behaviours.insert(b.name);
  std::string known;
  for (const std::string& b : behaviours) known += (known.empty() ? "" : ", ") + b;
  auto check_names = [&](const std::vector<std::string>& names, const char* option) {
    if (names.empty()) throw UsageError(std::string(option) + ": no behaviour given");
    std::set<std::string> seen;
    for (const std::string& n : names) {
      if (!behaviours.count(n))
        throw UsageError(std::string(option) + " " + n + ": scenario '" + s.name +
                         "' has no human behaviour of that name (it has " + known + ")");
      if (!seen.insert(n).second) throw UsageError(std::string(option) + " " + n + ": given twice");
    }
  };
  check_names(o.humans, "--human");
  check_names(o.beliefs, "--belief");
  for (const std::string& h : o.humans)
    for (const std::string& b : o.beliefs)
      if (!in.paper.find(h, b))
        throw UsageError(in.paper_path + ": no case for human " + h + ", belief " + b);
  if (!s.learning)
    throw UsageError("scenario '" + s.name +
                     "' has no learning section: the learning runs need one");

  if (!o.figures_dir.empty()) {
    auto all = [](const std::vector<std::string>& names) {
      return std::all_of(kFigureBehaviours.begin(), kFigureBehaviours.end(), [&](const auto& n) {
        return std::find(names.begin(), names.end(), n) != names.end();
      });
    };
    if (!all(o.humans) || !all(o.beliefs))
      throw UsageError("--figures needs all eight runs (courteous and stubborn human and belief)");
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::create_directories(o.figures_dir, ec);
    if (ec || !fs::is_directory(o.figures_dir))
      throw UsageError("--figures " + o.figures_dir + ": cannot create the directory" +
                       (ec ? ": " + ec.message() : std::string()));
    const fs::path probe = fs::path(o.figures_dir) / ".gpgstack-merging-write-test";
    const bool writable = static_cast<bool>(std::ofstream(probe) << "");
    fs::remove(probe, ec);
    if (!writable)
      throw UsageError("--figures " + o.figures_dir + ": the directory is not writable");
  }
}

simulation::ClosedLoopOptions apply_overrides(const ExperimentOptions& o, scenario::Scenario& s) {
  if (o.fit_bound_multipliers) s.learning->fit_bound_multipliers = true;
  if (o.rescale_lbfgs) {
    s.solver.inner.rescale_lbfgs_on_step_change = true;
    s.learning->solver.inner.rescale_lbfgs_on_step_change = true;
  }
  if (o.direction) s.solver.inner.direction = *o.direction;
  if (o.learning_direction) s.learning->solver.inner.direction = *o.learning_direction;
  if (o.stop_criterion) s.solver.inner.stop_criterion = *o.stop_criterion;
  s = simulation::with_limit_mode(std::move(s), o.limits);
  simulation::ClosedLoopOptions loop;
  loop.planner.solver = s.solver;
  loop.planner.warm_start_multipliers = o.warm_start_multipliers;
  loop.planner.warm_start_penalties = o.warm_start_penalties;
  loop.record_plans = !o.figures_dir.empty();
  loop.acceptance = o.acceptance;
  return loop;
}

Outcomes run_cases(const ExperimentOptions& o, const scenario::Scenario& scenario,
                   const simulation::ClosedLoopOptions& loop) {
  Outcomes outcomes;
  for (const bool learning : {false, true})
    for (const std::string& human : o.humans)
      for (const std::string& belief : o.beliefs) {
        const simulation::RunCase run{human, belief, learning};
        if (!o.quiet) std::fprintf(stderr, "running: %s ...\n", run.label().c_str());
        std::unique_ptr<simulation::OnlineBeliefLearner> learner;
        if (learning) learner = std::make_unique<simulation::OnlineBeliefLearner>(scenario);
        Outcome out;
        out.result = simulation::run_closed_loop(scenario, run, loop, learner.get());
        std::vector<double> gpg_t, gpg_e, learn_t, learn_e;
        for (const simulation::StepRecord& step : out.result.steps) {
          const solver::AlmStats& gpg = step.solves.front();  // the autonomous car's
          gpg_t.push_back(step.solve_seconds.front());
          gpg_e.push_back(gpg.inner.evaluations());
          out.gpg_limit_hits += stopped_on_limit(gpg.status);
          if (!learning) continue;
          learn_t.push_back(step.learning_seconds);
          learn_e.push_back(step.learning_stats.inner.evaluations());
          out.learning_limit_hits += stopped_on_limit(step.learning_stats.status);
        }
        out.gpg_seconds = summarize(gpg_t);
        out.gpg_evaluations = summarize(gpg_e);
        out.learning_seconds = summarize(learn_t);
        out.learning_evaluations = summarize(learn_e);
        outcomes.emplace(std::tuple{human, belief, learning}, std::move(out));
      }
  return outcomes;
}

void print_tables(const ExperimentOptions& o, const Inputs& in, const scenario::Scenario& scenario,
                  const Outcomes& outcomes) {
  std::printf(
      "\nLimits: %s. GPG: %s; learner: %s\n", std::string(solver::to_string(o.limits)).c_str(),
      describe_limits(scenario.solver).c_str(), describe_limits(scenario.learning->solver).c_str());
  std::printf(
      "\nClosed-loop potential (Σ_t of both players' stage costs, shared term in each) "
      "and max violation, %d steps\n",
      scenario.steps);
  std::printf("%-9s %-9s | %9s %9s %6s | %9s %9s %6s | %9s %9s | %9s %9s\n", "human", "belief",
              "P fixed", "paper", "ratio", "P learn", "paper", "ratio", "viol fix", "paper",
              "viol lrn", "paper");
  for (const std::string& h : o.humans)
    for (const std::string& b : o.beliefs) {
      const PaperCase& paper = *in.paper.find(h, b);
      const simulation::RunResult& f = outcome(outcomes, h, b, false).result;
      const simulation::RunResult& l = outcome(outcomes, h, b, true).result;
      std::printf("%-9s %-9s | %9.4f %9.4f %6.3f | %9.4f %9.4f %6.3f | %9.2e %9.2e | %9.2e %9.2e\n",
                  h.c_str(), b.c_str(), f.potential_shared_per_player, paper.potential_fixed,
                  ratio(f.potential_shared_per_player, paper.potential_fixed),
                  l.potential_shared_per_player, paper.potential_learning,
                  ratio(l.potential_shared_per_player, paper.potential_learning), f.max_violation,
                  paper.violation_fixed, l.max_violation, paper.violation_learning);
    }
  std::printf("(with the shared term counted once:");
  for (const std::string& h : o.humans)
    for (const std::string& b : o.beliefs)
      std::printf(" %s/%s %.4f|%.4f", h.c_str(), b.c_str(),
                  outcome(outcomes, h, b, false).result.potential_shared_once,
                  outcome(outcomes, h, b, true).result.potential_shared_once);
  std::printf(")\n");
  std::printf(
      "\nSafety: the smallest exact distance between two vehicles over the run, at the steps "
      "and between them [m] (margin of the plan check: %.2f m; collision model: %s), and the "
      "autonomous car's plans: applied / shifted / safe stop (refused by status, by check)\n",
      simulation::plan_check_margin(scenario.game),
      std::string(game::kCollisionModelNames.name(scenario.game.collision.model)).c_str());
  for (const std::string& h : o.humans)
    for (const std::string& b : o.beliefs)
      for (const bool learning : {false, true}) {
        const simulation::RunResult& r = outcome(outcomes, h, b, learning).result;
        planning::PlanGateCounts c;
        for (const auto& g : r.gate_counts) {
          c.applied += g.applied;
          c.shifted += g.shifted;
          c.safe_stops += g.safe_stops;
          c.failed_status += g.failed_status;
          c.failed_check += g.failed_check;
        }
        const bool gated = !r.steps.empty() && c.applied + c.shifted + c.safe_stops > 0;
        const auto name = [&](int v) {
          return v >= 0 ? scenario.game.vehicles[static_cast<std::size_t>(v)].name
                        : std::string("-");
        };
        std::printf("%-9s %-9s %-8s | min %7.3f (%s-%s, step %d) | ", h.c_str(), b.c_str(),
                    learning ? "learning" : "fixed", r.min_distance,
                    name(r.closest_pair[0]).c_str(), name(r.closest_pair[1]).c_str(),
                    r.closest_step);
        if (gated) {
          std::printf("%d / %d / %d (%d, %d)\n", c.applied, c.shifted, c.safe_stops,
                      c.failed_status, c.failed_check);
        } else {
          std::printf("all applied (plan acceptance: always)\n");
        }
      }

  std::printf("\nSolve times of the fixed-belief runs [ms]: the autonomous car's GPG per step\n");
  std::printf("%-9s %-9s | %8s %8s %8s %5s\n", "human", "belief", "GPG max", "mean", "p99",
              "limit");
  for (const std::string& h : o.humans)
    for (const std::string& b : o.beliefs) {
      const Outcome& f = outcome(outcomes, h, b, false);
      std::printf("%-9s %-9s | %8.3f %8.3f %8.3f %5d\n", h.c_str(), b.c_str(),
                  f.gpg_seconds.max * 1e3, f.gpg_seconds.mean * 1e3, f.gpg_seconds.p99 * 1e3,
                  f.gpg_limit_hits);
    }
  std::printf(
      "\nSolve times of the learning runs [ms]: the autonomous car's GPG per step and its "
      "learning update (paper: %s)\n",
      "Ryzen 7 PRO 4750U, Python + panocpy");
  std::printf("%-9s %-9s | %8s %8s %8s %5s | %8s %8s | %8s %8s %8s | %8s %8s\n", "human", "belief",
              "GPG max", "mean", "p99", "limit", "paper mx", "paper mn", "learn mx", "mean", "p99",
              "paper mx", "paper mn");
  for (const std::string& h : o.humans)
    for (const std::string& b : o.beliefs) {
      const PaperCase& paper = *in.paper.find(h, b);
      const Outcome& l = outcome(outcomes, h, b, true);
      std::printf(
          "%-9s %-9s | %8.3f %8.3f %8.3f %5d | %8.3f %8.3f | %8.3f %8.3f %8.3f | %8.3f %8.3f\n",
          h.c_str(), b.c_str(), l.gpg_seconds.max * 1e3, l.gpg_seconds.mean * 1e3,
          l.gpg_seconds.p99 * 1e3, l.gpg_limit_hits, paper.gpg_max * 1e3, paper.gpg_mean * 1e3,
          l.learning_seconds.max * 1e3, l.learning_seconds.mean * 1e3, l.learning_seconds.p99 * 1e3,
          paper.update_max * 1e3, paper.update_mean * 1e3);
    }
  std::printf(
      "\nWork per step (evaluations of the objective, the same on every machine): the "
      "autonomous car's GPG and learning update; limit: stopped on time or evaluations\n");
  std::printf("%-9s %-9s %-8s | %8s %8s %5s | %8s %8s %5s\n", "human", "belief", "run", "GPG max",
              "mean", "limit", "learn mx", "mean", "limit");
  for (const bool learning : {false, true})
    for (const std::string& h : o.humans)
      for (const std::string& b : o.beliefs) {
        const Outcome& r = outcome(outcomes, h, b, learning);
        std::printf("%-9s %-9s %-8s | %8.0f %8.1f %5d", h.c_str(), b.c_str(),
                    learning ? "learning" : "fixed", r.gpg_evaluations.max, r.gpg_evaluations.mean,
                    r.gpg_limit_hits);
        if (learning)
          std::printf(" | %8.0f %8.1f %5d\n", r.learning_evaluations.max,
                      r.learning_evaluations.mean, r.learning_limit_hits);
        else
          std::printf(" | %8s %8s %5s\n", "-", "-", "-");
      }
}

void write_figures(const ExperimentOptions& o, const scenario::Scenario& s,
                   const Outcomes& outcomes) {
  const std::string& dir = o.figures_dir;
  auto get = [&](const std::string& h, const std::string& b, bool learning) {
    return &outcome(outcomes, h, b, learning).result;
  };
  // The paper's Figures 3 and 4 (planned trajectories of the autonomous car at
  // steps 1 and 40) and Figure 5 (its estimate of the human's headway weight).
  const int car = 0;  // the autonomous car's planner
  const int first = 0, fortieth = std::min(39, s.steps - 1);
  auto frame = [](const std::string& h, const std::string& b, bool learning) {
    if (learning || h == b) return std::string("#2ca02c");
    return std::string(h == "courteous" ? "#ff7f0e" : "#d62728");  // suboptimal / dangerous
  };
  auto panels_for = [&](const std::vector<std::pair<std::string, std::string>>& cases,
                        bool learning) {
    std::vector<simulation::ScenePanel> panels;
    for (const auto& [h, b] : cases) {
      const simulation::RunResult* r = get(h, b, learning);
      for (int t : {first, fortieth})
        panels.push_back({h + " human, " + b + " belief" + (learning ? ", learning" : "") +
                              ": step " + std::to_string(t + 1),
                          &r->steps[static_cast<std::size_t>(t)], car, frame(h, b, learning)});
    }
    return panels;
  };
  const std::string fig3 = simulation::scene_grid_svg(
      s.game,
      panels_for({{"courteous", "courteous"},
                  {"courteous", "stubborn"},
                  {"stubborn", "stubborn"},
                  {"stubborn", "courteous"}},
                 false),
      2, -5, 70, "Planned trajectories of the red car, fixed belief (cf. the paper's Fig. 3)");
  const std::string fig4 = simulation::scene_grid_svg(
      s.game, panels_for({{"courteous", "stubborn"}, {"stubborn", "courteous"}}, true), 2, -5, 70,
      "Planned trajectories of the red car with online learning (cf. the paper's Fig. 4)");
  const int yellow = s.game.vehicle_index("yellow");
  const int headway = s.game.parameter_index(yellow, "headway");
  auto belief_series = [&](const std::string& h, const std::string& b, bool dashed) {
    simulation::Series series{"initial belief " + b, {}, "black", dashed};
    for (const auto& step : get(h, b, true)->steps)
      series.values.push_back(step.belief[static_cast<std::size_t>(headway)]);
    return series;
  };
  const std::string fig5 =
      simulation::line_plots_svg({{"Courteous vehicle",
                                   {belief_series("courteous", "courteous", false),
                                    belief_series("courteous", "stubborn", true)}},
                                  {"Stubborn vehicle",
                                   {belief_series("stubborn", "stubborn", false),
                                    belief_series("stubborn", "courteous", true)}}},
                                 "time step", "estimate of yellow's headway weight", 0.0, 10.0);
  write_file(dir + "/merging-fixed-belief.svg", fig3);
  write_file(dir + "/merging-learning.svg", fig4);
  write_file(dir + "/merging-headway-estimate.svg", fig5);
}

}  // namespace gpgstack::merging
