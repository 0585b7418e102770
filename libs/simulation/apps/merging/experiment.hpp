#pragma once
// The merging experiment tool in named steps: parse the options, load the inputs
// (scenario and the paper's values), check every option against them before the
// first run, apply the overrides, run the cases, print the tables, write the
// figures. main (merging_experiment.cpp) calls them in this order.
#include "paper_reference.hpp"

#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/simulation/closed_loop.hpp"

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace gpgstack::merging {

/// A bad option or input, found before any run: main prints it and exits with 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ExperimentOptions {
  /// Default: config/scenarios/merging.yaml of a checkout (from its top folder), else
  /// the installed one (<prefix>/share/gpgstack/config/scenarios/merging.yaml).
  std::string scenario_path = "config/scenarios/merging.yaml";
  std::string paper_path;  ///< empty: <scenario stem>.paper.yaml beside the scenario
  std::vector<std::string> humans{"courteous", "stubborn"};
  std::vector<std::string> beliefs{"courteous", "stubborn"};
  bool quiet = false;
  bool warm_start_multipliers = false, warm_start_penalties = false;
  bool fit_bound_multipliers = false, rescale_lbfgs = false;
  std::optional<solver::Direction> direction, learning_direction;
  std::optional<solver::StopCriterion> stop_criterion;
  solver::LimitMode limits = solver::LimitMode::Deterministic;
  std::string figures_dir;                               ///< empty: no figures
  std::optional<simulation::PlanAcceptance> acceptance;  ///< empty: the model's default
};

/// Step 1. Fills `options` from the command line. Returns an exit code when the
/// tool should stop now (0 after --help, 2 for a malformed command line).
std::optional<int> parse_options(int argc, char** argv, ExperimentOptions& options);

struct Inputs {
  scenario::Scenario scenario;
  PaperReference paper;
  std::string paper_path;
};

/// Step 2. Throws UsageError if the scenario or the paper's file cannot be read.
Inputs load_inputs(const ExperimentOptions& options);

/// Step 3. Every check that needs no run: behaviour names, the paper's rows,
/// --figures (all eight runs, a writable directory). Throws UsageError.
void validate(const ExperimentOptions& options, const Inputs& inputs);

/// Step 4. Applies the solver overrides and the limit mode to the scenario and
/// returns the closed-loop options of every run.
simulation::ClosedLoopOptions apply_overrides(const ExperimentOptions& options,
                                              scenario::Scenario& scenario);

struct Summary {
  double max = 0, mean = 0, p99 = 0;
};

struct Outcome {
  simulation::RunResult result;
  Summary gpg_seconds, learning_seconds;
  Summary gpg_evaluations, learning_evaluations;    ///< per step (the autonomous car's)
  int gpg_limit_hits = 0, learning_limit_hits = 0;  ///< stopped on time or evaluations
};

/// (human, belief, learning) → outcome.
using Outcomes = std::map<std::tuple<std::string, std::string, bool>, Outcome>;

/// Step 5. All human × belief × {fixed, learning} runs.
Outcomes run_cases(const ExperimentOptions& options, const scenario::Scenario& scenario,
                   const simulation::ClosedLoopOptions& loop);

/// Step 6. The potential/violation table, the timing tables and the work table,
/// headed by the limit mode that produced them.
void print_tables(const ExperimentOptions& options, const Inputs& inputs,
                  const scenario::Scenario& scenario, const Outcomes& outcomes);

/// Step 7. The paper's Figures 3-5 as SVG files. Throws std::runtime_error if a
/// file cannot be written.
void write_figures(const ExperimentOptions& options, const scenario::Scenario& scenario,
                   const Outcomes& outcomes);

}  // namespace gpgstack::merging
