#include "gpgstack/simulation/progress.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gpgstack::simulation {
namespace {

double wrapped_heading(double psi) { return std::remainder(psi, 2.0 * M_PI); }

bool heading_settled(const scenario::Goal& goal, const Eigen::Vector4d& x) {
  return std::abs(wrapped_heading(x[2])) <= goal.heading_tolerance;
}

// Distance from y to the nearest lane centre of the road.
double lane_offset(const game::Road& road, double y) {
  double best = std::numeric_limits<double>::infinity();
  for (const double c : road.lane_centres) best = std::min(best, std::abs(y - c));
  return best;
}

}  // namespace

bool goal_holds(const scenario::Scenario& scenario, const scenario::Goal& goal,
                const std::vector<Eigen::Vector4d>& states) {
  const Eigen::Vector4d& x = states[static_cast<std::size_t>(goal.vehicle)];
  switch (goal.type) {
    case scenario::Goal::Type::Lane:
      return std::abs(x[1] - goal.lane_y) <= goal.lateral_tolerance && heading_settled(goal, x);
    case scenario::Goal::Type::Pass: {
      const Eigen::Vector4d& o = states[static_cast<std::size_t>(goal.other)];
      const game::VehicleShape& mine = scenario.game.vehicles[goal.vehicle].shape;
      const game::VehicleShape& theirs = scenario.game.vehicles[goal.other].shape;
      // Along the road (x): the car's rear beyond the other's front.
      const bool ahead = x[0] - mine.lr > o[0] + theirs.lf;
      return ahead && lane_offset(scenario.game.road, x[1]) <= goal.lateral_tolerance &&
             heading_settled(goal, x);
    }
    case scenario::Goal::Type::Reach: return x[0] >= goal.x;
  }
  return false;
}

std::vector<CarProgress> measure_progress(const scenario::Scenario& scenario,
                                          const std::vector<int>& cars,
                                          const std::vector<std::vector<Eigen::Vector4d>>& states) {
  std::vector<CarProgress> out;
  for (const int car : cars) {
    CarProgress p;
    p.vehicle = car;
    const scenario::Goal* goal = nullptr;
    for (const scenario::Goal& g : scenario.goals)
      if (g.vehicle == car) goal = &g;
    p.has_goal = goal != nullptr;
    const auto c = static_cast<std::size_t>(car);
    for (std::size_t t = 0; t < states.size(); ++t) {
      const Eigen::Vector4d& x = states[t][c];
      if (std::abs(x[3]) < kSlowSpeed) p.slow_seconds += scenario.game.ts;
      if (t > 0) p.distance += (x.head<2>() - states[t - 1][c].head<2>()).norm();
      if (goal && !p.completed && goal_holds(scenario, *goal, states[t])) {
        p.completed = true;
        p.completed_step = static_cast<int>(t);
      }
      p.final_state = x;
    }
    out.push_back(p);
  }
  return out;
}

std::vector<CarProgress> measure_progress(const scenario::Scenario& scenario,
                                          const RunResult& run) {
  std::vector<int> cars;
  for (const int p : run.autonomous_players)
    cars.push_back(scenario.game.players[static_cast<std::size_t>(p)]);
  std::vector<std::vector<Eigen::Vector4d>> states;
  states.reserve(run.steps.size());
  for (const StepRecord& step : run.steps) states.push_back(step.states);
  return measure_progress(scenario, cars, states);
}

std::string goal_verdict(bool has_goal, bool completed, int completed_step) {
  if (!has_goal) return "no goal";
  if (!completed) return "NOT DONE";
  return "done, step " + std::to_string(completed_step);
}

}  // namespace gpgstack::simulation
