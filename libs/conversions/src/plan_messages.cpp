#include "gpgstack/conversions/plan_messages.hpp"

#include "gpgstack/conversions/game_messages.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gpgstack::conversions {

void fill_plan(game::GpgProblem& problem, int vehicle, const solver::Vec& u,
               const solver::AlmStats& stats, messages::Plan& plan) {
  const game::GameDefinition& def = problem.definition();
  if (vehicle < 0 || vehicle >= static_cast<int>(def.vehicles.size()))
    throw std::invalid_argument("plan: vehicle " + std::to_string(vehicle) + " is not a player");
  plan_inputs(problem.layout(), vehicle, u, plan.inputs);
  plan.horizon = problem.layout().horizon;
  plan.step_time = def.ts;
  plan.predictions.resize(def.vehicles.size());
  for (std::size_t v = 0; v < def.vehicles.size(); ++v) {
    messages::PredictedTrajectory& p = plan.predictions[v];
    p.vehicle_id = static_cast<int>(v);
    const std::vector<Eigen::Vector4d>& x = problem.trajectory(u, static_cast<int>(v));
    p.states.resize(4 * x.size());
    for (std::size_t k = 0; k < x.size(); ++k)
      for (int i = 0; i < 4; ++i) p.states[4 * k + static_cast<std::size_t>(i)] = x[k][i];
  }
  plan.solver = solver_figures(stats);
}

void fill_estimates(const game::GameDefinition& def, const std::vector<double>& theta,
                    const std::vector<int>& learned, messages::ParameterEstimates& out) {
  if (theta.size() != def.parameters.size())
    throw std::invalid_argument("estimates: θ has " + std::to_string(theta.size()) +
                                " entries, the game " + std::to_string(def.parameters.size()));
  out.estimates.clear();
  for (std::size_t v = 0; v < def.vehicles.size(); ++v) {
    const game::VehicleRole role = def.vehicles[v].role;
    const auto learns_this = [&](int j) {
      return def.parameters[static_cast<std::size_t>(j)].vehicle == static_cast<int>(v);
    };
    if (role == game::VehicleRole::Obstacle ||
        (role == game::VehicleRole::Autonomous &&
         std::none_of(learned.begin(), learned.end(), learns_this)))
      continue;
    messages::ParameterEstimate e;
    e.vehicle_id = static_cast<int>(v);
    for (std::size_t j = 0; j < def.parameters.size(); ++j) {
      if (def.parameters[j].vehicle != static_cast<int>(v)) continue;
      if (std::find(learned.begin(), learned.end(), static_cast<int>(j)) != learned.end())
        e.learned.push_back(static_cast<int>(e.parameters.size()));
      e.parameters.push_back(theta[j]);
    }
    out.estimates.push_back(std::move(e));
  }
}

std::string estimates_problem(const game::GameDefinition& def,
                              const messages::ParameterEstimates& in) {
  for (std::size_t i = 0; i < in.estimates.size(); ++i) {
    const messages::ParameterEstimate& e = in.estimates[i];
    const auto where = [&] {
      return "estimates[" + std::to_string(i) + "] (vehicle " + std::to_string(e.vehicle_id) + ")";
    };
    if (e.vehicle_id < 0 || e.vehicle_id >= static_cast<int>(def.vehicles.size()))
      return where() + ": the game has no such vehicle";
    if (def.vehicles[e.vehicle_id].role == game::VehicleRole::Obstacle)
      return where() + ": '" + def.vehicles[e.vehicle_id].name + "' is an obstacle, not a player";
    const auto k = static_cast<std::size_t>(
        std::count_if(def.parameters.begin(), def.parameters.end(),
                      [&](const game::Parameter& p) { return p.vehicle == e.vehicle_id; }));
    if (k != e.parameters.size())
      return where() + ": " + std::to_string(e.parameters.size()) + " parameters, '" +
             def.vehicles[e.vehicle_id].name + "' has " + std::to_string(k);
    for (std::size_t j = 0; j < e.parameters.size(); ++j)
      if (!std::isfinite(e.parameters[j]))
        return where() + ": parameters[" + std::to_string(j) + "] is not finite";
  }
  return {};
}

void apply_estimates(const game::GameDefinition& def, const messages::ParameterEstimates& in,
                     std::vector<double>& theta) {
  if (theta.size() != def.parameters.size())
    throw std::invalid_argument("estimates: θ has " + std::to_string(theta.size()) +
                                " entries, the game " + std::to_string(def.parameters.size()));
  // Everything is checked before θ changes (a refused estimate changes nothing),
  // then written in place: no allocation, and no message built unless it fails.
  if (std::string why = estimates_problem(def, in); !why.empty())
    throw std::invalid_argument(std::move(why));
  for (const messages::ParameterEstimate& e : in.estimates) {
    std::size_t k = 0;
    for (std::size_t j = 0; j < def.parameters.size(); ++j)
      if (def.parameters[j].vehicle == e.vehicle_id) theta[j] = e.parameters[k++];
  }
}

}  // namespace gpgstack::conversions
