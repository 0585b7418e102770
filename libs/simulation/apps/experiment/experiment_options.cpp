// The experiment tool's options: parsed, checked against the scenario, applied.
#include "experiment_helpers.hpp"

namespace gpgstack::experiment {

using namespace detail;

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
                 "with the product-form model), converged (converged solves only) or checked "
                 "(converged or stopped on a limit, and passing the independent check at the "
                 "margin; default with the exact model)")
      ->check(CLI::IsMember(names_of(car::kPlanAcceptanceNames)));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  // The checks above admit only table names, so every parse succeeds.
  o.limits = *solver::parse_limit_mode(limits);
  if (!acceptance.empty()) o.acceptance = car::kPlanAcceptanceNames.parse(acceptance);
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

}  // namespace gpgstack::experiment
