// Runs a scenario's closed-loop experiment in one process (the paper's merging
// scenario by default) and prints its tables, next to the paper's numbers where
// the scenario has them. The steps are in experiment/experiment.hpp.
#include "experiment/experiment.hpp"

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  using namespace gpgstack::experiment;
  try {
    ExperimentOptions options;
    if (const std::optional<int> exit_code = parse_options(argc, argv, options)) return *exit_code;
    Inputs inputs = load_inputs(options);
    validate(options, inputs);
    gpgstack::scenario::Scenario scenario = inputs.scenario;
    const gpgstack::simulation::ClosedLoopOptions loop = apply_overrides(options, scenario);
    const Outcomes outcomes = run_cases(options, scenario, loop);
    print_tables(options, inputs, scenario, outcomes);
    if (!options.trajectory_csv.empty()) write_trajectory_csv(options, scenario, outcomes);
    if (!options.figures_dir.empty()) write_figures(options, scenario, outcomes);
    return 0;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  } catch (...) {
    std::fprintf(stderr, "error: unknown exception\n");
    return 1;
  }
}
