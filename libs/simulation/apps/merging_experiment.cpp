// Runs the paper's merging experiment in one process and prints the closed-loop
// potential/violation table and the timing table next to the paper's numbers.
#include "gpgstack/game/scenario.hpp"
#include "gpgstack/simulation/closed_loop.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <map>
#include <numeric>
#include <string>
#include <vector>

using namespace gpgstack;

namespace {

// The paper's tables (potential_violation.csv, timing_learning_reduced.csv).
struct PaperRow {
  double potential_fixed, potential_learning, violation_fixed, violation_learning;
  double gpg_max, gpg_mean, learn_max, learn_mean;  // timing: learning runs [s]
};
const std::map<std::pair<std::string, std::string>, PaperRow> kPaper = {
    {{"courteous", "courteous"}, {36.1757919623, 36.1734551045, 0, 0, 0.012943, 0.0025610, 0.005521, 0.0017260}},
    {{"courteous", "stubborn"}, {74.5530504414, 35.9573532389, 0, 0, 0.093539, 0.0127627, 0.103011, 0.0255025}},
    {{"stubborn", "courteous"}, {125.4973078423, 44.4726490458, 3.6669081268, 0.0086314009, 0.036776, 0.0117786, 0.102345, 0.0427574}},
    {{"stubborn", "stubborn"}, {44.1246099017, 44.1251950346, 0.0095409141, 0.0097823581, 0.059985, 0.0130962, 0.101903, 0.0306740}},
};

struct TimeSummary {
  double max = 0, mean = 0, p99 = 0;
  int limit_hits = 0;
};

TimeSummary summarize(std::vector<double> t) {
  TimeSummary s;
  if (t.empty()) return s;
  std::sort(t.begin(), t.end());
  s.max = t.back();
  s.mean = std::accumulate(t.begin(), t.end(), 0.0) / static_cast<double>(t.size());
  s.p99 = t[std::min(t.size() - 1, static_cast<std::size_t>(0.99 * static_cast<double>(t.size())))];
  return s;
}

double ratio(double ours, double paper) { return paper != 0 ? ours / paper : 0.0; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"gpgstack merging experiment: the paper's closed-loop runs in one process"};
  std::string scenario_path = "config/scenarios/merging.yaml";
  std::vector<std::string> humans{"courteous", "stubborn"}, beliefs{"courteous", "stubborn"};
  bool quiet = false;
  app.add_option("-s,--scenario", scenario_path, "scenario file")->check(CLI::ExistingFile);
  app.add_option("--human", humans, "true behaviour(s) of the human (default: both)");
  app.add_option("--belief", beliefs, "initial belief(s) of the autonomous car (default: both)");
  app.add_flag("-q,--quiet", quiet, "no per-run progress");
  CLI11_PARSE(app, argc, argv);

  game::Scenario scenario;
  try {
    scenario = game::load_scenario(scenario_path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }

  simulation::ClosedLoopOptions options;
  options.planner.solver = scenario.solver;
  struct Outcome {
    simulation::RunResult result;
    TimeSummary gpg;
  };
  std::map<std::pair<std::string, std::string>, Outcome> fixed;
  for (const std::string& human : humans)
    for (const std::string& belief : beliefs) {
      const simulation::RunCase run{human, belief, false};
      if (!quiet) std::fprintf(stderr, "running: %s ...\n", run.label().c_str());
      Outcome o;
      try {
        o.result = simulation::run_closed_loop(scenario, run, options, nullptr);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 2;
      }
      std::vector<double> times;
      for (const auto& step : o.result.steps) {
        times.push_back(step.solve_seconds.front());
        const auto status = step.solves.front().status;
        if (status == solver::SolverStatus::TimeLimit) ++o.gpg.limit_hits;
      }
      const int hits = o.gpg.limit_hits;
      o.gpg = summarize(times);
      o.gpg.limit_hits = hits;
      fixed.emplace(std::make_pair(human, belief), std::move(o));
    }

  std::printf("\nClosed-loop potential and max violation over %d steps (fixed belief)\n",
              scenario.steps);
  std::printf("%-10s %-10s | %12s %12s %7s | %12s | %11s %11s\n", "human", "belief",
              "potential", "paper", "ratio", "shared once", "violation", "paper");
  for (const auto& [key, o] : fixed) {
    const PaperRow& paper = kPaper.at(key);
    std::printf("%-10s %-10s | %12.4f %12.4f %7.3f | %12.4f | %11.3e %11.3e\n", key.first.c_str(),
                key.second.c_str(), o.result.potential_shared_per_player, paper.potential_fixed,
                ratio(o.result.potential_shared_per_player, paper.potential_fixed),
                o.result.potential_shared_once, o.result.max_violation, paper.violation_fixed);
  }
  std::printf("\nAutonomous car's GPG solve time per step [ms] (paper: learning runs, Ryzen 7 PRO 4750U)\n");
  std::printf("%-10s %-10s | %9s %9s %9s %9s | %9s %9s\n", "human", "belief", "max", "mean", "p99",
              "limit hits", "paper max", "paper mean");
  for (const auto& [key, o] : fixed) {
    const PaperRow& paper = kPaper.at(key);
    std::printf("%-10s %-10s | %9.3f %9.3f %9.3f %10d | %9.3f %10.3f\n", key.first.c_str(),
                key.second.c_str(), o.gpg.max * 1e3, o.gpg.mean * 1e3, o.gpg.p99 * 1e3,
                o.gpg.limit_hits, paper.gpg_max * 1e3, paper.gpg_mean * 1e3);
  }
  return 0;
}
