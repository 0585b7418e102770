#include "planner_core.hpp"

#include <algorithm>

namespace gpgstack::planner {

car::PlanAcceptance service_acceptance(const game::GameDefinition& def, solver::LimitMode limits) {
  const car::PlanAcceptance a = car::default_acceptance(def);
  return a == car::PlanAcceptance::Always && limits == solver::LimitMode::Realtime
             ? car::PlanAcceptance::Converged
             : a;
}

namespace {
car::CarOptions car_options(const game::GameDefinition& def, solver::LimitMode limits) {
  car::CarOptions options = car::default_car_options(def);
  options.acceptance = service_acceptance(def, limits);
  return options;
}
}  // namespace

PlannerCore::PlannerCore(const scenario::Scenario& scenario, int vehicle, const std::string& belief,
                         solver::LimitMode limits, const std::string& unshared_belief,
                         std::int64_t loaded_ns)
    : car_(scenario.game, vehicle, scenario.beliefs_of(vehicle, belief, unshared_belief),
           {.solver = solver::with_limit_mode(scenario.solver, limits)},
           car_options(scenario.game, limits)),
      composer_(car_.definition(), vehicle, car_.planner().parameters(), loaded_ns),
      max_time_(car_.planner().solver_options().max_time) {}

void PlannerCore::apply_estimates(const messages::ParameterEstimates& estimates) {
  composer_.apply_estimates(estimates);
  car_.planner().set_parameters(composer_.theta());
}

void PlannerCore::set_shared(const std::vector<messages::VehicleParameters>& valid,
                             std::size_t count) {
  composer_.set_shared(valid, count);
  car_.planner().set_parameters(composer_.theta());
}

void PlannerCore::set_own_parameter(int index, double value) {
  composer_.set_own_parameter(index, value);
  car_.planner().set_parameters(composer_.theta());
}

const car::SolvedPlan& PlannerCore::solve(const messages::WorldState& world,
                                          std::optional<std::chrono::nanoseconds> budget) {
  conversions::from_world_state(definition(), world, state_);
  return solve(state_, world.cycle, world.stamp_ns, budget);
}

const car::SolvedPlan& PlannerCore::solve(const conversions::GameState& state, std::uint64_t cycle,
                                          std::int64_t world_stamp_ns,
                                          std::optional<std::chrono::nanoseconds> budget) {
  solver::AlmSolver::Options& options = car_.planner().solver_options();
  options.max_time = max_time_;
  if (budget) {
    const solver::Seconds b = std::max(solver::Seconds(0.0), solver::Seconds(*budget));
    options.max_time = std::min(max_time_, b);
  }
  car::SolvedPlan& solved = car_.solve(state.states, cycle, world_stamp_ns);
  for (messages::PredictedTrajectory& p : solved.plan.predictions) {
    p.parameter_source = composer_.source(p.vehicle_id);
    p.parameter_age_s = composer_.age_s(p.vehicle_id, world_stamp_ns);
  }
  return solved;
}

}  // namespace gpgstack::planner
