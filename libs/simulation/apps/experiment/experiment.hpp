#pragma once
// The experiment tool in named steps, for any scenario: parse the options, load
// the inputs (the scenario and, where it has them, the paper's values), check
// every option against them before the first run, apply the overrides, run the
// cases, print the tables, write the trajectory file and the figures. main
// (experiment_main.cpp) calls them in this order.
//
// A run is a behaviour of the humans (the true parameters of every human that
// defines it), an initial belief of the autonomous cars (the same behaviour name,
// as their estimate), and fixed or learning. The choices come from the scenario's
// own behaviour names; a scene without humans has one choice, "-" (the file's
// parameters). Every autonomous car plans its own game; in learning runs each
// has its own learner.
#include "paper_reference.hpp"

#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/simulation/closed_loop.hpp"
#include "gpgstack/simulation/sample_summary.hpp"

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace gpgstack::experiment {

/// A bad option or input, found before any run: main prints it and exits with 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The behaviour choice of a scene without humans: the file's parameters.
inline const std::string kNoBehaviour = "-";

struct ExperimentOptions {
  /// Default: config/scenarios/merging.yaml of a checkout (from its top folder), else
  /// the installed one (<prefix>/share/gpgstack/config/scenarios/merging.yaml).
  std::string scenario_path = "config/scenarios/merging.yaml";
  /// The paper's values: empty: <scenario stem>.paper.yaml beside the scenario if
  /// there is one (else none are printed); given: that file, which must exist.
  std::string paper_path;
  /// True behaviours of the humans and initial beliefs; empty: all of the
  /// scenario's human behaviours, in file order (validate fills them in).
  std::vector<std::string> humans, beliefs;
  /// "fixed" and/or "learning"; empty: both, or fixed only for a scene that learns
  /// nothing (validate fills it in).
  std::vector<std::string> runs;
  bool quiet = false;
  bool warm_start_multipliers = false, warm_start_penalties = false;
  bool fit_bound_multipliers = false, rescale_lbfgs = false;
  std::optional<solver::Direction> direction, learning_direction;
  std::optional<solver::StopCriterion> stop_criterion;
  solver::LimitMode limits = solver::LimitMode::Deterministic;
  std::string figures_dir;                        ///< empty: no figures
  std::string trajectory_csv;                     ///< empty: no trajectory file
  std::optional<car::PlanAcceptance> acceptance;  ///< empty: the model's default
};

/// Parses argv into options. Returns an exit code when the program should stop
/// (--help: 0; a malformed command line: 2 after printing why).
std::optional<int> parse_options(int argc, char** argv, ExperimentOptions& options);

struct Inputs {
  scenario::Scenario scenario;
  std::optional<PaperReference> paper;  ///< only where the scenario has one
  std::string paper_path;
};

/// Loads the scenario and the paper's values; throws UsageError naming the file.
Inputs load_inputs(const ExperimentOptions& options);

/// Checks every option against the inputs and fills in the defaults (behaviours,
/// runs); throws UsageError with the reason. Creates the figures folder and the
/// trajectory file's folder, and checks both are writable, before any run.
void validate(ExperimentOptions& options, const Inputs& inputs);

/// The scenario with the solver overrides and limit mode applied, and the loop's
/// options.
simulation::ClosedLoopOptions apply_overrides(const ExperimentOptions& options,
                                              scenario::Scenario& scenario);

/// One solver's work over a run: wall time and evaluations per step.
struct SolveWork {
  simulation::SampleSummary seconds, evaluations;
  int limit_hits = 0;  ///< stopped on time or evaluations
};

struct Outcome {
  simulation::RunResult result;
  std::vector<SolveWork> gpg;       ///< per player, in players order
  std::vector<SolveWork> learning;  ///< per autonomous car (learning runs)
};

/// Keyed by (human behaviour, belief, learning).
using Outcomes = std::map<std::tuple<std::string, std::string, bool>, Outcome>;

/// Runs every chosen case (fixed runs first), with per-run progress on stderr.
Outcomes run_cases(const ExperimentOptions& options, const scenario::Scenario& scenario,
                   const simulation::ClosedLoopOptions& loop);

/// The potential and violation table, the safety table, the solve-time table of
/// every player and learner, and (with the paper's values) the paper's timing.
void print_tables(const ExperimentOptions& options, const Inputs& inputs,
                  const scenario::Scenario& scenario, const Outcomes& outcomes);

/// One row per vehicle per step of every run (--trajectory-csv).
void write_trajectory_csv(const ExperimentOptions& options, const scenario::Scenario& scenario,
                          const Outcomes& outcomes);

/// The planned trajectories of the first autonomous car at the first step and at
/// step 40 (or the last) of every run, and every learned parameter of every human
/// over time in the learning runs, as SVG files in options.figures_dir.
void write_figures(const ExperimentOptions& options, const scenario::Scenario& scenario,
                   const Outcomes& outcomes);

}  // namespace gpgstack::experiment
