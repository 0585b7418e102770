// The experiment tool's runs and the files it writes (trajectories, figures).
#include "experiment_helpers.hpp"

namespace gpgstack::experiment {

using namespace detail;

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

void write_trajectory_csv(const ExperimentOptions& o, const scenario::Scenario& s,
                          const Outcomes& outcomes) {
  std::ofstream out(o.trajectory_csv);
  out << "human,belief,run,step,vehicle,role,px,py,heading,speed,input0,input1,plan\n";
  out.precision(10);
  for (const auto& [key, r] : outcomes)
    for (const simulation::StepRecord& step : r.result.steps)
      for (std::size_t v = 0; v < s.game.vehicles.size(); ++v) {
        const game::Vehicle& veh = s.game.vehicles[v];
        // What the vehicle's plan did: an autonomous car's decision, a human's
        // solver status, nothing for an obstacle.
        std::string plan = "-";
        const auto it =
            std::find(s.game.players.begin(), s.game.players.end(), static_cast<int>(v));
        if (it != s.game.players.end()) {
          const std::size_t p = static_cast<std::size_t>(it - s.game.players.begin());
          plan = veh.role == game::VehicleRole::Autonomous
                     ? std::string(car::kPlanOutcomeNames.name(step.outcomes[p])) + ":" +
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
