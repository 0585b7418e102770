// Runs the paper's merging experiment in one process and prints the closed-loop
// potential/violation table and the timing table next to the paper's numbers.
#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/simulation/closed_loop.hpp"
#include "gpgstack/simulation/online_belief_learner.hpp"
#include "gpgstack/simulation/svg_figures.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <memory>
#include <string>
#include <tuple>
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

bool write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) {
    std::fprintf(stderr, "error: cannot write %s\n", path.c_str());
    return false;
  }
  std::fprintf(stderr, "wrote %s\n", path.c_str());
  return true;
}

// The paper's Figures 3 and 4 (planned trajectories of the autonomous car at steps
// 1 and 40) and Figure 5 (its estimate of the human's headway weight over time).
template <class Get>
bool write_figures(const scenario::Scenario& s, const std::string& dir, Get&& get) {
  std::filesystem::create_directories(dir);
  const int car = 0;  // the autonomous car's planner
  const int first = 0, fortieth = std::min(39, s.steps - 1);
  auto frame = [](const std::string& h, const std::string& b, bool learning) {
    if (learning || h == b) return std::string("#2ca02c");
    return std::string(h == "courteous" ? "#ff7f0e" : "#d62728");  // suboptimal / dangerous
  };
  auto panels_for = [&](const std::vector<std::pair<std::string, std::string>>& cases, bool learning) {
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
      panels_for({{"courteous", "courteous"}, {"courteous", "stubborn"}, {"stubborn", "stubborn"},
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
  const std::string fig5 = simulation::line_plots_svg(
      {{"Courteous vehicle", {belief_series("courteous", "courteous", false),
                              belief_series("courteous", "stubborn", true)}},
       {"Stubborn vehicle", {belief_series("stubborn", "stubborn", false),
                             belief_series("stubborn", "courteous", true)}}},
      "time step", "estimate of yellow's headway weight", 0.0, 10.0);
  return write_file(dir + "/merging-fixed-belief.svg", fig3) &&
         write_file(dir + "/merging-learning.svg", fig4) &&
         write_file(dir + "/merging-headway-estimate.svg", fig5);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"gpgstack merging experiment: the paper's closed-loop runs in one process"};
  std::string scenario_path = "config/scenarios/merging.yaml";
  std::vector<std::string> humans{"courteous", "stubborn"}, beliefs{"courteous", "stubborn"};
  bool quiet = false, warm_multipliers = false, warm_penalties = false, fit_bounds = false,
       rescale_lbfgs = false;
  std::string stop_criterion, figures_dir, direction, learning_direction;
  app.add_option("-s,--scenario", scenario_path, "scenario file")->check(CLI::ExistingFile);
  app.add_option("--human", humans, "true behaviour(s) of the human (default: both)");
  app.add_option("--belief", beliefs, "initial belief(s) of the autonomous car (default: both)");
  app.add_flag("-q,--quiet", quiet, "no per-run progress");
  app.add_flag("--warm-start-multipliers", warm_multipliers,
               "keep the GPG's ALM multipliers between steps (the paper resets them)");
  app.add_flag("--warm-start-penalties", warm_penalties,
               "keep the GPG's penalties between steps (the paper resets them)");
  app.add_option("--figures", figures_dir,
                 "write the paper's Figures 3-5 as SVG files into this directory (all 8 runs needed)");
  app.add_flag("--fit-bound-multipliers", fit_bounds,
               "start the learner's bound multipliers where they explain saturated inputs (paper: 0)");
  app.add_flag("--rescale-lbfgs", rescale_lbfgs,
               "GPG and learner: rescale the L-BFGS pairs when the step size changes (paper: flush)");
  app.add_option("--direction", direction, "override the GPG's inner direction")
      ->check(CLI::IsMember({"lbfgs", "structured_lbfgs"}));
  app.add_option("--learning-direction", learning_direction,
                 "override the learner's inner direction (gauss_newton_cg: CG on the Gauss-Newton "
                 "model of the KKT residual)")
      ->check(CLI::IsMember({"lbfgs", "structured_lbfgs", "gauss_newton_cg"}));
  app.add_option("--stop-criterion", stop_criterion, "override the GPG's inner stop criterion")
      ->check(CLI::IsMember({"approx_kkt", "fixed_point_residual", "projected_gradient"}));
  CLI11_PARSE(app, argc, argv);

  scenario::Scenario scenario;
  try {
    scenario = scenario::load_scenario(scenario_path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }

  if (!scenario.learning) {
    std::fprintf(stderr, "error: %s: the experiment's learning runs need a learning section\n",
                 scenario_path.c_str());
    return 2;
  }
  if (fit_bounds) scenario.learning->fit_bound_multipliers = true;
  if (rescale_lbfgs) {
    scenario.solver.inner.rescale_lbfgs_on_step_change = true;
    scenario.learning->solver.inner.rescale_lbfgs_on_step_change = true;
  }
  if (direction == "structured_lbfgs") {
    scenario.solver.inner.direction = solver::Direction::StructuredLbfgs;
  }
  if (learning_direction == "lbfgs")
    scenario.learning->solver.inner.direction = solver::Direction::Lbfgs;
  if (learning_direction == "structured_lbfgs")
    scenario.learning->solver.inner.direction = solver::Direction::StructuredLbfgs;
  if (learning_direction == "gauss_newton_cg")
    scenario.learning->solver.inner.direction = solver::Direction::GaussNewtonCg;
  simulation::ClosedLoopOptions options;
  options.planner.solver = scenario.solver;
  options.planner.warm_start_multipliers = warm_multipliers;
  options.planner.warm_start_penalties = warm_penalties;
  options.record_plans = !figures_dir.empty();
  if (stop_criterion == "fixed_point_residual")
    options.planner.solver.inner.stop_criterion = solver::StopCriterion::FixedPointResidual;
  if (stop_criterion == "projected_gradient")
    options.planner.solver.inner.stop_criterion = solver::StopCriterion::ProjectedGradient;
  struct Outcome {
    simulation::RunResult result;
    TimeSummary gpg, learning;
    int learning_limit_hits = 0;
  };
  using Key = std::tuple<std::string, std::string, bool>;
  std::map<Key, Outcome> outcomes;
  for (const bool learning : {false, true})
    for (const std::string& human : humans)
      for (const std::string& belief : beliefs) {
        const simulation::RunCase run{human, belief, learning};
        if (!quiet) std::fprintf(stderr, "running: %s ...\n", run.label().c_str());
        Outcome o;
        try {
          std::unique_ptr<simulation::OnlineBeliefLearner> learner;
          if (learning) learner = std::make_unique<simulation::OnlineBeliefLearner>(scenario);
          o.result = simulation::run_closed_loop(scenario, run, options, learner.get());
        } catch (const std::exception& e) {
          std::fprintf(stderr, "error: %s\n", e.what());
          return 2;
        }
        std::vector<double> gpg_times, learn_times;
        int gpg_hits = 0;
        for (const auto& step : o.result.steps) {
          gpg_times.push_back(step.solve_seconds.front());
          if (step.solves.front().status == solver::SolverStatus::TimeLimit) ++gpg_hits;
          if (learning) learn_times.push_back(step.learning_seconds);
        }
        o.gpg = summarize(gpg_times);
        o.gpg.limit_hits = gpg_hits;
        o.learning = summarize(learn_times);
        outcomes.emplace(Key{human, belief, learning}, std::move(o));
      }

  auto get = [&](const std::string& h, const std::string& b, bool l) -> const Outcome* {
    const auto it = outcomes.find(Key{h, b, l});
    return it == outcomes.end() ? nullptr : &it->second;
  };
  std::printf("\nClosed-loop potential (Σ_t of both players' stage costs, shared term in each) "
              "and max violation, %d steps\n", scenario.steps);
  std::printf("%-9s %-9s | %9s %9s %6s | %9s %9s %6s | %9s %9s | %9s %9s\n", "human", "belief",
              "P fixed", "paper", "ratio", "P learn", "paper", "ratio", "viol fix", "paper",
              "viol lrn", "paper");
  for (const std::string& h : humans)
    for (const std::string& b : beliefs) {
      const PaperRow& paper = kPaper.at({h, b});
      const Outcome* f = get(h, b, false);
      const Outcome* l = get(h, b, true);
      std::printf("%-9s %-9s | %9.4f %9.4f %6.3f | %9.4f %9.4f %6.3f | %9.2e %9.2e | %9.2e %9.2e\n",
                  h.c_str(), b.c_str(), f->result.potential_shared_per_player, paper.potential_fixed,
                  ratio(f->result.potential_shared_per_player, paper.potential_fixed),
                  l->result.potential_shared_per_player, paper.potential_learning,
                  ratio(l->result.potential_shared_per_player, paper.potential_learning),
                  f->result.max_violation, paper.violation_fixed, l->result.max_violation,
                  paper.violation_learning);
    }
  std::printf("(with the shared term counted once:");
  for (const std::string& h : humans)
    for (const std::string& b : beliefs)
      std::printf(" %s/%s %.4f|%.4f", h.c_str(), b.c_str(),
                  get(h, b, false)->result.potential_shared_once,
                  get(h, b, true)->result.potential_shared_once);
  std::printf(")\n");

  std::printf("\nSolve times of the fixed-belief runs [ms]: the autonomous car's GPG per step\n");
  std::printf("%-9s %-9s | %8s %8s %8s %5s\n", "human", "belief", "GPG max", "mean", "p99", "limit");
  for (const std::string& h : humans)
    for (const std::string& b : beliefs) {
      const Outcome* f = get(h, b, false);
      std::printf("%-9s %-9s | %8.3f %8.3f %8.3f %5d\n", h.c_str(), b.c_str(), f->gpg.max * 1e3,
                  f->gpg.mean * 1e3, f->gpg.p99 * 1e3, f->gpg.limit_hits);
    }
  std::printf("\nSolve times of the learning runs [ms]: the autonomous car's GPG per step and its "
              "learning update (paper: Ryzen 7 PRO 4750U, Python + panocpy)\n");
  std::printf("%-9s %-9s | %8s %8s %8s %5s | %8s %8s | %8s %8s %8s | %8s %8s\n", "human", "belief",
              "GPG max", "mean", "p99", "limit", "paper mx", "paper mn", "learn mx", "mean", "p99",
              "paper mx", "paper mn");
  for (const std::string& h : humans)
    for (const std::string& b : beliefs) {
      const PaperRow& paper = kPaper.at({h, b});
      const Outcome* l = get(h, b, true);
      std::printf("%-9s %-9s | %8.3f %8.3f %8.3f %5d | %8.3f %8.3f | %8.3f %8.3f %8.3f | %8.3f %8.3f\n",
                  h.c_str(), b.c_str(), l->gpg.max * 1e3, l->gpg.mean * 1e3, l->gpg.p99 * 1e3,
                  l->gpg.limit_hits, paper.gpg_max * 1e3, paper.gpg_mean * 1e3,
                  l->learning.max * 1e3, l->learning.mean * 1e3, l->learning.p99 * 1e3,
                  paper.learn_max * 1e3, paper.learn_mean * 1e3);
    }
  if (!figures_dir.empty()) {
    if (humans.size() != 2 || beliefs.size() != 2) {
      std::fprintf(stderr, "error: --figures needs all eight runs (no --human/--belief)\n");
      return 2;
    }
    if (!write_figures(scenario, figures_dir, [&](const std::string& h, const std::string& b,
                                                  bool l) { return &get(h, b, l)->result; }))
      return 2;
  }
  return 0;
}
