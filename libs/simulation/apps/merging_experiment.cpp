// Runs the paper's merging experiment in one process and prints the closed-loop
// potential/violation table and the timing table next to the paper's numbers.
// The steps are in merging/experiment.hpp.
#include "merging/experiment.hpp"

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  using namespace gpgstack::merging;
  try {
    ExperimentOptions options;
    if (const std::optional<int> exit_code = parse_options(argc, argv, options)) return *exit_code;
    Inputs inputs = load_inputs(options);
    validate(options, inputs);
    gpgstack::scenario::Scenario scenario = inputs.scenario;
    const gpgstack::simulation::ClosedLoopOptions loop = apply_overrides(options, scenario);
    const Outcomes outcomes = run_cases(options, scenario, loop);
    print_tables(options, inputs, scenario, outcomes);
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
