#include "experiment.hpp"

#include "gpgstack/config/config_error.hpp"

#include "gpgstack/planning/plan_gate.hpp"
#include "gpgstack/simulation/online_belief_learner.hpp"
#include "gpgstack/simulation/progress.hpp"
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

namespace gpgstack::experiment {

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

const Outcome* find(const Outcomes& outcomes, const std::string& h, const std::string& b,
                    bool learning) {
  const auto it = outcomes.find({h, b, learning});
  return it == outcomes.end() ? nullptr : &it->second;
}

// The RunCase name of a behaviour choice ("-": the file's parameters).
std::string behaviour_of(const std::string& choice) {
  return choice == kNoBehaviour ? std::string() : choice;
}

const char* run_name(bool learning) { return learning ? "learning" : "fixed"; }

std::string role_name(game::VehicleRole role) {
  return std::string(game::kVehicleRoleNames.name(role));
}

// Fails with a clear message unless `dir` exists (or can be made) and is writable.
void require_writable_directory(const std::string& dir, const std::string& option) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw UsageError(option + " " + dir + ": cannot create the directory" +
                     (ec ? ": " + ec.message() : std::string()));
  const fs::path probe = fs::path(dir) / ".gpgstack-experiment-write-test";
  const bool writable = static_cast<bool>(std::ofstream(probe) << "");
  fs::remove(probe, ec);
  if (!writable) throw UsageError(option + " " + dir + ": the directory is not writable");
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
  CLI::App app{
      "gpgstack experiment: closed-loop runs of a scenario in one process (any humans, any "
      "autonomous cars, any behaviour names), with tables of potential, safety and solve times"};
  std::string direction, learning_direction, stop_criterion, limits(solver::to_string(o.limits));
  app.add_option("-s,--scenario", o.scenario_path, "scenario file")->check(CLI::ExistingFile);
  app.add_option("--paper", o.paper_path,
                 "the paper's reference values (default: <scenario>.paper.yaml beside the "
                 "scenario, where there is one; none are printed otherwise)");
  app.add_option("--human", o.humans,
                 "true behaviour(s) of the humans (default: every behaviour the scenario's "
                 "humans define)");
  app.add_option("--belief", o.beliefs,
                 "initial belief(s) of the autonomous cars (default: the same behaviours)");
  app.add_option("--runs", o.runs,
                 "fixed and/or learning (default: both; fixed only for a scene without a "
                 "learning section)")
      ->check(CLI::IsMember({"fixed", "learning"}));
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
  app.add_option("--figures", o.figures_dir,
                 "write the planned trajectories of every run and every learned parameter over "
                 "time as SVG files into this directory");
  app.add_option("--trajectory-csv", o.trajectory_csv,
                 "write one row per vehicle per step of every run: run, step, vehicle, role, "
                 "pose, speed, applied inputs, plan status");
  app.add_flag(
      "--fit-bound-multipliers", o.fit_bound_multipliers,
      "start the learner's bound multipliers where they explain saturated inputs (paper: 0)");
  app.add_flag(
      "--rescale-lbfgs", o.rescale_lbfgs,
      "GPG and learner: rescale the L-BFGS pairs when the step size changes (paper: flush)");
  app.add_option("--direction", direction,
                 "override the GPG's inner direction (gauss_newton_cg: CG on the exact Hessian of "
                 "the potential and the Gauss-Newton model of the constraints)")
      ->check(CLI::IsMember(names_of(solver::kDirectionNames)));
  app.add_option("--learning-direction", learning_direction,
                 "override the learner's inner direction (gauss_newton_cg: CG on the Gauss-Newton "
                 "model of the KKT residual)")
      ->check(CLI::IsMember(names_of(solver::kDirectionNames)));
  app.add_option("--stop-criterion", stop_criterion, "override the GPG's inner stop criterion")
      ->check(CLI::IsMember(names_of(solver::kStopCriterionNames)));
  std::string acceptance;
  app.add_option("--plan-acceptance", acceptance,
                 "which plans the autonomous cars apply: always (the paper's protocol; default "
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
    const std::filesystem::path beside = p.parent_path() / (p.stem().string() + ".paper.yaml");
    if (!std::filesystem::exists(beside)) return in;  // this scenario has no paper values
    in.paper_path = beside.string();
  }
  try {
    in.paper = load_paper_reference(in.paper_path);
  } catch (const config::ConfigError& e) {
    throw UsageError(std::string(e.what()) + " (the paper's values; choose the file with --paper)");
  }
  return in;
}

void validate(ExperimentOptions& o, const Inputs& in) {
  const scenario::Scenario& s = in.scenario;
  std::vector<std::string> behaviours;  // of the human vehicles, in file order
  for (const scenario::Behaviour& b : s.behaviours)
    if (s.game.vehicles[static_cast<std::size_t>(b.vehicle)].role == game::VehicleRole::Human &&
        std::find(behaviours.begin(), behaviours.end(), b.name) == behaviours.end())
      behaviours.push_back(b.name);
  const bool has_humans =
      std::any_of(s.game.vehicles.begin(), s.game.vehicles.end(),
                  [](const game::Vehicle& v) { return v.role == game::VehicleRole::Human; });
  if (behaviours.empty()) behaviours.push_back(kNoBehaviour);  // the file's parameters
  std::string known;
  for (const std::string& b : behaviours) known += (known.empty() ? "" : ", ") + b;
  auto check_names = [&](std::vector<std::string>& names, const char* option) {
    if (names.empty()) names = behaviours;
    std::set<std::string> seen;
    for (const std::string& n : names) {
      if (std::find(behaviours.begin(), behaviours.end(), n) == behaviours.end())
        throw UsageError(std::string(option) + " " + n + ": scenario '" + s.name +
                         "' has no human behaviour of that name (it has " + known + ")");
      if (!seen.insert(n).second) throw UsageError(std::string(option) + " " + n + ": given twice");
    }
  };
  check_names(o.humans, "--human");
  check_names(o.beliefs, "--belief");

  const bool has_autonomous = std::any_of(s.game.players.begin(), s.game.players.end(), [&](int v) {
    return s.game.vehicles[v].role == game::VehicleRole::Autonomous;
  });
  const bool can_learn = s.learning.has_value() && has_humans && has_autonomous;
  if (o.runs.empty()) {
    o.runs = {"fixed"};
    if (can_learn) o.runs.push_back("learning");
  }
  std::set<std::string> seen_runs;
  for (const std::string& r : o.runs)
    if (!seen_runs.insert(r).second) throw UsageError("--runs " + r + ": given twice");
  if (seen_runs.count("learning") && !can_learn)
    throw UsageError("--runs learning: scenario '" + s.name + "' " +
                     (!s.learning   ? "has no learning section"
                      : !has_humans ? "has no human to learn about"
                                    : "has no autonomous car to learn"));
  if (in.paper)
    for (const std::string& h : o.humans)
      for (const std::string& b : o.beliefs)
        if (!in.paper->find(h, b))
          throw UsageError(in.paper_path + ": no case for human " + h + ", belief " + b +
                           " (choose the runs with --human and --belief)");

  if (!o.figures_dir.empty()) {
    if (!has_autonomous)
      throw UsageError("--figures: scenario '" + s.name +
                       "' has no autonomous car whose plans could be drawn");
    require_writable_directory(o.figures_dir, "--figures");
  }
  if (!o.trajectory_csv.empty()) {
    namespace fs = std::filesystem;
    const fs::path file(o.trajectory_csv);
    if (fs::is_directory(file))
      throw UsageError("--trajectory-csv " + o.trajectory_csv + ": is a directory, not a file");
    const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
    require_writable_directory(dir.string(), "--trajectory-csv");
  }
}

simulation::ClosedLoopOptions apply_overrides(const ExperimentOptions& o, scenario::Scenario& s) {
  if (s.learning) {
    if (o.fit_bound_multipliers) s.learning->fit_bound_multipliers = true;
    if (o.rescale_lbfgs) s.learning->solver.inner.rescale_lbfgs_on_step_change = true;
    if (o.learning_direction) s.learning->solver.inner.direction = *o.learning_direction;
  }
  if (o.rescale_lbfgs) s.solver.inner.rescale_lbfgs_on_step_change = true;
  if (o.direction) s.solver.inner.direction = *o.direction;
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
  for (const bool learning : {false, true}) {
    if (std::find(o.runs.begin(), o.runs.end(), run_name(learning)) == o.runs.end()) continue;
    for (const std::string& human : o.humans)
      for (const std::string& belief : o.beliefs) {
        const simulation::RunCase run{behaviour_of(human), behaviour_of(belief), learning};
        if (!o.quiet)
          std::fprintf(stderr, "running: human %s, belief %s, %s ...\n", human.c_str(),
                       belief.c_str(), run_name(learning));
        const simulation::OnlineLearners learners =
            learning ? simulation::make_online_learners(scenario) : simulation::OnlineLearners{};
        Outcome out;
        out.result = simulation::run_closed_loop(scenario, run, loop, learners.pointers);
        const std::size_t players = scenario.game.players.size();
        const std::size_t cars = out.result.autonomous_players.size();
        std::vector<std::vector<double>> gpg_t(players), gpg_e(players);
        std::vector<std::vector<double>> learn_t(cars), learn_e(cars);
        out.gpg.resize(players);
        out.learning.resize(learning ? cars : 0);
        for (const simulation::StepRecord& step : out.result.steps) {
          for (std::size_t p = 0; p < players; ++p) {
            gpg_t[p].push_back(step.solve_seconds[p]);
            gpg_e[p].push_back(step.solves[p].inner.evaluations());
            out.gpg[p].limit_hits += stopped_on_limit(step.solves[p].status);
          }
          for (std::size_t a = 0; a < step.learning_stats.size(); ++a) {
            learn_t[a].push_back(step.learning_seconds[a]);
            learn_e[a].push_back(step.learning_stats[a].inner.evaluations());
            out.learning[a].limit_hits += stopped_on_limit(step.learning_stats[a].status);
          }
        }
        for (std::size_t p = 0; p < players; ++p) {
          out.gpg[p].seconds = simulation::summarize(gpg_t[p]);
          out.gpg[p].evaluations = simulation::summarize(gpg_e[p]);
        }
        for (std::size_t a = 0; a < out.learning.size(); ++a) {
          out.learning[a].seconds = simulation::summarize(learn_t[a]);
          out.learning[a].evaluations = simulation::summarize(learn_e[a]);
        }
        outcomes.emplace(std::tuple{human, belief, learning}, std::move(out));
      }
  }
  return outcomes;
}

namespace {

// Column width of the behaviour names (at least the paper's 9).
int name_width(const ExperimentOptions& o) {
  std::size_t w = 9;
  for (const auto* list : {&o.humans, &o.beliefs})
    for (const std::string& n : *list) w = std::max(w, n.size());
  return static_cast<int>(w);
}

std::string mode_text(const ExperimentOptions& o) {
  return "[" + std::string(solver::to_string(o.limits)) + " limits]";
}

void print_potential_table(const ExperimentOptions& o, const Inputs& in,
                           const scenario::Scenario& s, const Outcomes& outcomes) {
  const int w = name_width(o);
  const bool paper = in.paper.has_value();
  std::printf(
      "\nClosed-loop potential (Σ_t of every player's stage costs, shared terms in each) and max "
      "violation (the paper's measure), %d steps %s\n",
      s.steps, mode_text(o).c_str());
  std::printf("%-*s %-*s | %9s%s | %9s%s | %9s%s | %9s%s\n", w, "human", w, "belief", "P fixed",
              paper ? "     paper  ratio" : "", "P learn", paper ? "     paper  ratio" : "",
              "viol fix", paper ? "     paper" : "", "viol lrn", paper ? "     paper" : "");
  for (const std::string& h : o.humans)
    for (const std::string& b : o.beliefs) {
      const PaperCase* pc = paper ? in.paper->find(h, b) : nullptr;
      std::printf("%-*s %-*s |", w, h.c_str(), w, b.c_str());
      for (const bool learning : {false, true}) {
        const Outcome* r = find(outcomes, h, b, learning);
        const double ref = pc ? (learning ? pc->potential_learning : pc->potential_fixed) : 0;
        if (r) {
          std::printf(" %9.4f", r->result.potential_shared_per_player);
          if (pc)
            std::printf(" %9.4f %6.3f", ref, ratio(r->result.potential_shared_per_player, ref));
        } else {
          std::printf(" %9s", "-");
          if (pc) std::printf(" %9.4f %6s", ref, "-");
        }
        std::printf(" |");
      }
      for (const bool learning : {false, true}) {
        const Outcome* r = find(outcomes, h, b, learning);
        if (r) {
          std::printf(" %9.2e", r->result.max_violation);
        } else {
          std::printf(" %9s", "-");
        }
        if (pc) std::printf(" %9.2e", learning ? pc->violation_learning : pc->violation_fixed);
        std::printf(learning ? "\n" : " |");
      }
    }
  std::printf("(with the shared terms counted once:");
  for (const auto& [key, r] : outcomes)
    std::printf(" %s/%s/%s %.4f", std::get<0>(key).c_str(), std::get<1>(key).c_str(),
                run_name(std::get<2>(key)), r.result.potential_shared_once);
  std::printf(")\n");
}

void print_progress_table(const ExperimentOptions& o, const scenario::Scenario& s,
                          const Outcomes& outcomes) {
  const int w = name_width(o);
  std::printf(
      "\nProgress: did each autonomous car do what it is in the scene for (its goal), at which "
      "step, how far it drove and how long it stood (below %.1f m/s) %s\n",
      simulation::kSlowSpeed, mode_text(o).c_str());
  for (const auto& [key, out] : outcomes)
    for (const simulation::CarProgress& p : simulation::measure_progress(s, out.result)) {
      std::printf("%-*s %-*s %-8s | %-8s ", w, std::get<0>(key).c_str(), w,
                  std::get<1>(key).c_str(), run_name(std::get<2>(key)),
                  s.game.vehicles[static_cast<std::size_t>(p.vehicle)].name.c_str());
      std::printf("%-13s ",
                  simulation::goal_verdict(p.has_goal, p.completed, p.completed_step).c_str());
      std::printf("| %6.1f m driven, %4.1f s standing | ends at x %6.1f y %5.2f v %5.2f\n",
                  p.distance, p.slow_seconds, p.final_state[0], p.final_state[1], p.final_state[3]);
    }
}

void print_safety_table(const ExperimentOptions& o, const scenario::Scenario& s,
                        const Outcomes& outcomes) {
  const int w = name_width(o);
  std::printf(
      "\nSafety: the smallest exact distance between two vehicles over the run, at the steps and "
      "between them [m] (margin of the plan check: %.2f m; collision model: %s), and the "
      "autonomous cars' plans: applied / shifted / safe stop (refused by status, by check) %s\n",
      planning::plan_check_margin(s.game),
      std::string(game::kCollisionModelNames.name(s.game.collision.model)).c_str(),
      mode_text(o).c_str());
  const auto name = [&](int v) {
    return v >= 0 ? s.game.vehicles[static_cast<std::size_t>(v)].name : std::string("-");
  };
  for (const auto& [key, out] : outcomes) {
    const simulation::RunResult& r = out.result;
    planning::PlanGateCounts c;
    for (const auto& g : r.gate_counts) {
      c.applied += g.applied;
      c.shifted += g.shifted;
      c.safe_stops += g.safe_stops;
      c.failed_status += g.failed_status;
      c.failed_check += g.failed_check;
    }
    std::printf("%-*s %-*s %-8s | min %7.3f (%s-%s, step %d) | ", w, std::get<0>(key).c_str(), w,
                std::get<1>(key).c_str(), run_name(std::get<2>(key)), r.min_distance,
                name(r.closest_pair[0]).c_str(), name(r.closest_pair[1]).c_str(), r.closest_step);
    if (c.applied + c.shifted + c.safe_stops > 0) {
      std::printf("%d / %d / %d (%d, %d)\n", c.applied, c.shifted, c.safe_stops, c.failed_status,
                  c.failed_check);
    } else {
      std::printf("all applied (plan acceptance: always)\n");
    }
  }
}

void print_timing_table(const ExperimentOptions& o, const scenario::Scenario& s,
                        const Outcomes& outcomes) {
  const int w = name_width(o);
  std::printf(
      "\nSolve times and work per step of every player's GPG and every autonomous car's "
      "learning update: wall time [ms] and evaluations of the objective (the same on every "
      "machine); limit: stopped on time or evaluations %s\n",
      mode_text(o).c_str());
  std::printf("%-*s %-*s %-8s | %-12s %-10s %-8s | %8s %8s %8s | %8s %8s %5s\n", w, "human", w,
              "belief", "run", "vehicle", "role", "solve", "mean", "p99", "max", "ev mean",
              "ev max", "limit");
  const auto row = [&](const auto& key, const std::string& vehicle, const std::string& role,
                       const char* what, const SolveWork& work) {
    std::printf("%-*s %-*s %-8s | %-12s %-10s %-8s | %8.3f %8.3f %8.3f | %8.1f %8.0f %5d\n", w,
                std::get<0>(key).c_str(), w, std::get<1>(key).c_str(), run_name(std::get<2>(key)),
                vehicle.c_str(), role.c_str(), what, work.seconds.mean * 1e3,
                work.seconds.p99 * 1e3, work.seconds.max * 1e3, work.evaluations.mean,
                work.evaluations.max, work.limit_hits);
  };
  for (const auto& [key, out] : outcomes) {
    // The autonomous cars first (the planners a vehicle runs), then the simulated humans.
    for (const bool autonomous : {true, false})
      for (std::size_t p = 0; p < out.gpg.size(); ++p) {
        const game::Vehicle& v = s.game.vehicles[static_cast<std::size_t>(s.game.players[p])];
        if ((v.role == game::VehicleRole::Autonomous) != autonomous) continue;
        row(key, v.name, role_name(v.role), "gpg", out.gpg[p]);
      }
    for (std::size_t a = 0; a < out.learning.size(); ++a) {
      const int p = out.result.autonomous_players[a];
      const game::Vehicle& v = s.game.vehicles[static_cast<std::size_t>(s.game.players[p])];
      row(key, v.name, role_name(v.role), "learning", out.learning[a]);
    }
  }
}

// The paper's timing table of the learning runs, beside the first autonomous car's.
void print_paper_timing(const ExperimentOptions& o, const Inputs& in, const Outcomes& outcomes) {
  if (!in.paper) return;
  const int w = name_width(o);
  std::printf(
      "\nThe learning runs beside the paper's timing [ms] (paper: %s): the first autonomous "
      "car's GPG per step and its learning update %s\n",
      "Ryzen 7 PRO 4750U, Python + panocpy", mode_text(o).c_str());
  std::printf("%-*s %-*s | %8s %8s | %8s %8s | %8s %8s | %8s %8s\n", w, "human", w, "belief",
              "GPG max", "mean", "paper mx", "paper mn", "learn mx", "mean", "paper mx",
              "paper mn");
  for (const std::string& h : o.humans)
    for (const std::string& b : o.beliefs) {
      const Outcome* l = find(outcomes, h, b, true);
      const PaperCase* pc = in.paper->find(h, b);
      if (!l || !pc || l->result.autonomous_players.empty() || l->learning.empty()) continue;
      const SolveWork& gpg = l->gpg[static_cast<std::size_t>(l->result.autonomous_players[0])];
      const SolveWork& learn = l->learning[0];
      std::printf("%-*s %-*s | %8.3f %8.3f | %8.3f %8.3f | %8.3f %8.3f | %8.3f %8.3f\n", w,
                  h.c_str(), w, b.c_str(), gpg.seconds.max * 1e3, gpg.seconds.mean * 1e3,
                  pc->gpg_max * 1e3, pc->gpg_mean * 1e3, learn.seconds.max * 1e3,
                  learn.seconds.mean * 1e3, pc->update_max * 1e3, pc->update_mean * 1e3);
    }
}

}  // namespace

void print_tables(const ExperimentOptions& o, const Inputs& in, const scenario::Scenario& scenario,
                  const Outcomes& outcomes) {
  std::printf("\nScenario %s: %zu vehicles, %zu of them deciding; limits: %s. GPG: %s",
              scenario.name.c_str(), scenario.game.vehicles.size(), scenario.game.players.size(),
              std::string(solver::to_string(o.limits)).c_str(),
              describe_limits(scenario.solver).c_str());
  if (scenario.learning)
    std::printf("; learner: %s", describe_limits(scenario.learning->solver).c_str());
  std::printf("\n");
  print_progress_table(o, scenario, outcomes);
  print_potential_table(o, in, scenario, outcomes);
  print_safety_table(o, scenario, outcomes);
  print_timing_table(o, scenario, outcomes);
  print_paper_timing(o, in, outcomes);
}

void write_trajectory_csv(const ExperimentOptions& o, const scenario::Scenario& s,
                          const Outcomes& outcomes) {
  std::ofstream out(o.trajectory_csv);
  out << "human,belief,run,step,vehicle,role,px,py,heading,speed,input0,input1,plan\n";
  out.precision(10);
  for (const auto& [key, r] : outcomes)
    for (const simulation::StepRecord& step : r.result.steps)
      for (std::size_t v = 0; v < s.game.vehicles.size(); ++v) {
        const game::Vehicle& veh = s.game.vehicles[v];
        // What the vehicle's plan did: an autonomous car's gate outcome, a human's
        // solver status, nothing for an obstacle.
        std::string plan = "-";
        const auto it =
            std::find(s.game.players.begin(), s.game.players.end(), static_cast<int>(v));
        if (it != s.game.players.end()) {
          const std::size_t p = static_cast<std::size_t>(it - s.game.players.begin());
          plan = veh.role == game::VehicleRole::Autonomous
                     ? std::string(planning::kPlanOutcomeNames.name(step.outcomes[p])) + ":" +
                           std::string(solver::to_string(step.solves[p].status))
                     : std::string(solver::to_string(step.solves[p].status));
        }
        const Eigen::Vector4d& x = step.states[v];
        const Eigen::Vector2d& u = step.inputs[v];
        out << std::get<0>(key) << ',' << std::get<1>(key) << ',' << run_name(std::get<2>(key))
            << ',' << step.step << ',' << veh.name << ',' << role_name(veh.role) << ',' << x[0]
            << ',' << x[1] << ',' << x[2] << ',' << x[3] << ',' << u[0] << ',' << u[1] << ','
            << plan << '\n';
      }
  if (!out) throw std::runtime_error("cannot write " + o.trajectory_csv);
  std::fprintf(stderr, "wrote %s\n", o.trajectory_csv.c_str());
}

void write_figures(const ExperimentOptions& o, const scenario::Scenario& s,
                   const Outcomes& outcomes) {
  const std::string& dir = o.figures_dir;
  int car = -1;  // the first autonomous car, as an index into players
  for (std::size_t p = 0; p < s.game.players.size() && car < 0; ++p)
    if (s.game.vehicles[static_cast<std::size_t>(s.game.players[p])].role ==
        game::VehicleRole::Autonomous)
      car = static_cast<int>(p);
  const std::string car_name = s.game.vehicles[static_cast<std::size_t>(s.game.players[car])].name;
  const int first = 0, later = std::min(39, s.steps - 1);
  // The paper's frame colours: right belief or learning green, a belief too
  // stubborn orange (suboptimal), too courteous red (dangerous); any other wrong
  // belief orange.
  auto frame = [](const std::string& h, const std::string& b, bool learning) {
    if (learning || h == b) return std::string("#2ca02c");
    return std::string(b == "courteous" ? "#d62728" : "#ff7f0e");
  };
  for (const bool learning : {false, true}) {
    std::vector<simulation::ScenePanel> panels;
    double x_min = 1e300, x_max = -1e300;
    for (const auto& [key, r] : outcomes) {
      if (std::get<2>(key) != learning) continue;
      const auto& [h, b, l] = key;
      for (int t : {first, later}) {
        const simulation::StepRecord& step = r.result.steps[static_cast<std::size_t>(t)];
        for (const auto& trajectory : step.plans[static_cast<std::size_t>(car)])
          for (const Eigen::Vector4d& x : trajectory) {
            x_min = std::min(x_min, x[0]);
            x_max = std::max(x_max, x[0]);
          }
        panels.push_back({h + " human, " + b + " belief" + (l ? ", learning" : "") + ": step " +
                              std::to_string(t + 1),
                          &step, car, frame(h, b, l)});
      }
    }
    if (panels.empty()) continue;
    const std::string svg =
        simulation::scene_grid_svg(s.game, panels, 2, x_min - 5, x_max + 5,
                                   "Planned trajectories of " + car_name +
                                       (learning ? " with online learning" : ", fixed belief"));
    write_file(dir + "/" + s.name + (learning ? "-learning.svg" : "-fixed-belief.svg"), svg);
  }
  // Every learned parameter of every human, as each autonomous car estimated it:
  // one file per parameter, each with its own scale.
  if (!s.learning) return;
  static const char* kColours[] = {"black", "#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd"};
  for (int index : s.learning->problem.learned) {
    const game::Parameter& param = s.game.parameters[static_cast<std::size_t>(index)];
    const std::string owner = s.game.vehicles[static_cast<std::size_t>(param.vehicle)].name;
    std::vector<simulation::Series> series;
    double y_max = 0;
    int colour = 0;
    for (const auto& [key, r] : outcomes) {
      if (!std::get<2>(key)) continue;
      const std::size_t cars = r.result.autonomous_players.size();
      for (std::size_t a = 0; a < cars; ++a) {
        const int car_vehicle =
            s.game.players[static_cast<std::size_t>(r.result.autonomous_players[a])];
        // The car's name only where there are several.
        const std::string by =
            cars > 1 ? s.game.vehicles[static_cast<std::size_t>(car_vehicle)].name + ": " : "";
        simulation::Series line{by + std::get<0>(key) + " / " + std::get<1>(key),
                                {},
                                kColours[colour++ % 6],
                                std::get<0>(key) != std::get<1>(key)};
        for (const simulation::StepRecord& step : r.result.steps) {
          line.values.push_back(step.beliefs[a][static_cast<std::size_t>(index)]);
          y_max = std::max(y_max, line.values.back());
        }
        series.push_back(std::move(line));
      }
    }
    if (series.empty()) continue;
    write_file(dir + "/" + s.name + "-estimate-" + owner + "-" + param.name + ".svg",
               simulation::line_plots_svg(
                   {{owner + "'s " + param.name + " (human / initial belief)", std::move(series)}},
                   "time step", "estimate", 0.0, y_max > 0 ? 1.1 * y_max : 1.0));
  }
}

}  // namespace gpgstack::experiment
