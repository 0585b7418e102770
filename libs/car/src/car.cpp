#include "gpgstack/car/car.hpp"

#include "gpgstack/conversions/plan_messages.hpp"
#include "gpgstack/game/dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace gpgstack::car {

PlanAcceptance default_acceptance(const game::GameDefinition& def) {
  return def.collision.model != game::CollisionModel::ProductForm ? PlanAcceptance::Checked
                                                                  : PlanAcceptance::Always;
}

double plan_check_margin(const game::GameDefinition& def) {
  return default_acceptance(def) == PlanAcceptance::Checked ? def.collision.margin : 0.0;
}

CarOptions default_car_options(const game::GameDefinition& def) {
  CarOptions options;
  options.acceptance = default_acceptance(def);
  options.check.margin = plan_check_margin(def);
  return options;
}

CarCounts& CarCounts::operator+=(const CarCounts& o) {
  applied += o.applied;
  shifted += o.shifted;
  safe_stops += o.safe_stops;
  failed_status += o.failed_status;
  failed_check += o.failed_check;
  not_finite += o.not_finite;
  return *this;
}

namespace {
int player_vehicle(const game::GameDefinition& def, int vehicle) {
  if (std::find(def.players.begin(), def.players.end(), vehicle) == def.players.end())
    throw std::invalid_argument("car: vehicle " + std::to_string(vehicle) +
                                " does not decide in the game");
  return vehicle;
}
}  // namespace

Car::Car(const game::GameDefinition& definition, int vehicle, std::vector<double> theta,
         planning::GpgPlannerOptions planner, CarOptions options)
    : planner_(definition, std::move(theta), std::move(planner)),
      layout_(&planner_.problem().layout()),
      vehicle_(player_vehicle(definition, vehicle)),
      options_(options),
      solve_checker_(planner_.definition(), options.check),
      fallback_checker_(planner_.definition(), options.check),
      contingency_(planner_.definition(), vehicle, options.safe_stop) {
  solved_.plan.vehicle_id = vehicle_;
}

SolvedPlan& Car::solve(const std::vector<Eigen::Vector4d>& states, std::uint64_t cycle,
                       std::int64_t world_stamp_ns) {
  // After missed cycles (a planner stopped or starved) the previous solution is
  // shifted by as many steps, or dropped once it is a horizon old.
  const int steps = steps_since(last_cycle_, cycle);
  last_cycle_ = cycle;
  SolvedPlan& s = solved_;
  s.stats = planner_.plan(states, steps);
  game::GpgProblem& problem = planner_.problem();
  const solver::Vec& x = planner_.solution().x;
  conversions::fill_plan(problem, vehicle_, x, s.stats, s.plan);
  s.plan.vehicle_id = vehicle_;
  s.plan.cycle = cycle;
  s.plan.world_stamp_ns = world_stamp_ns;
  s.plan.status = messages::PlanStatus::Solved;
  s.plan.fallback_age = 0;
  s.states = states;  // sizes equal from cycle to cycle: no allocation
  s.x = x;
  s.held = problem.held_inputs();
  s.finite =
      x.allFinite() && std::all_of(s.plan.predictions.begin(), s.plan.predictions.end(),
                                   [](const messages::PredictedTrajectory& p) {
                                     return std::all_of(p.states.begin(), p.states.end(),
                                                        [](double v) { return std::isfinite(v); });
                                   });
  s.status_acceptable =
      s.stats.status == solver::SolverStatus::Converged || solver::is_limit(s.stats.status);
  s.check.reset();
  if (options_.acceptance == PlanAcceptance::Checked && s.finite && s.status_acceptable)
    s.check = solve_checker_.check(problem.layout(), states, s.held, x,
                                   {vehicle_, definition().fallback_stages});
  return s;
}

bool Car::accepts(const SolvedPlan& solved) {
  using Refusal = CarDecision::Refusal;
  if (!solved.finite) {
    ++counts_.not_finite;
    decision_.refusal = Refusal::NotFinite;
    return false;
  }
  switch (options_.acceptance) {
    case PlanAcceptance::Always: return true;
    case PlanAcceptance::Converged:
      if (solved.stats.status == solver::SolverStatus::Converged) return true;
      break;
    case PlanAcceptance::Checked:
      if (!solved.status_acceptable) break;
      if (solved.check && solved.check->passed) return true;
      ++counts_.failed_check;
      decision_.refusal = Refusal::Check;
      return false;
  }
  ++counts_.failed_status;
  decision_.refusal = Refusal::Status;
  return false;
}

const CarDecision& Car::decided(PlanOutcome outcome, const messages::Plan& plan) {
  contingency_.follow(plan);
  const messages::Plan& followed = contingency_.plan();
  decision_.outcome = outcome;
  decision_.plan = &followed;
  decision_.input = {followed.inputs[0], followed.inputs[1]};
  switch (outcome) {
    case PlanOutcome::Applied: ++counts_.applied; break;
    case PlanOutcome::Shifted: ++counts_.shifted; break;
    case PlanOutcome::SafeStop: ++counts_.safe_stops; break;
  }
  return decision_;
}

bool Car::keeps_shifted(const SolvedPlan& solved, const messages::Plan* shifted) {
  // The fallbacks: the followed plan shifted to this cycle (its stages while
  // fewer than fallback_stages have gone, then braking along its path), and
  // braking now. Each is checked with its braking tail against the other
  // vehicles' motion as the new solve predicts it.
  const game::GameDefinition& def = definition();
  const game::Vehicle& vehicle = def.vehicles[static_cast<std::size_t>(vehicle_)];
  const game::GameLayout& layout = *layout_;
  const Eigen::Vector4d& x0 = solved.states[static_cast<std::size_t>(vehicle_)];
  const int n_in = game::input_size(vehicle.dynamics);
  const auto candidate_with = [&](const std::vector<double>& inputs) {
    candidate_ = solved.x;  // sizes equal: no allocation
    for (int k = 0; k < def.horizon; ++k)
      for (int i = 0; i < n_in; ++i)
        candidate_[layout.input_index(vehicle_, k) + i] =
            inputs[2 * static_cast<std::size_t>(k) + static_cast<std::size_t>(i)];
  };
  double shifted_distance = -std::numeric_limits<double>::infinity();
  if (shifted != nullptr) {
    contingency_.rollout(*shifted, x0, rollout_);
    candidate_with(rollout_);
    const planning::PlanCheckResult& r =
        fallback_checker_.check(layout, solved.states, solved.held, candidate_,
                                {vehicle_, stages_to_apply(*shifted, def.fallback_stages)});
    if (r.passed) return true;
    shifted_distance = r.min_distance;
  }
  planning::safe_stop_plan(vehicle, def.ts, x0, def.horizon, options_.safe_stop, stop_inputs_,
                           stop_states_);
  candidate_with(stop_inputs_);
  const planning::PlanCheckResult& r =
      fallback_checker_.check(layout, solved.states, solved.held, candidate_, {vehicle_, 0});
  return shifted != nullptr && !r.passed && shifted_distance >= r.min_distance;
}

const CarDecision& Car::decide(const SolvedPlan& solved) {
  decision_.refusal = CarDecision::Refusal::None;
  if (accepts(solved)) return decided(PlanOutcome::Applied, solved.plan);
  const std::uint64_t cycle = solved.plan.cycle;
  const std::int64_t stamp = solved.plan.world_stamp_ns;
  const Eigen::Vector4d& x0 = solved.states[static_cast<std::size_t>(vehicle_)];
  if (options_.acceptance == PlanAcceptance::Checked && solved.finite) {
    const messages::Plan* shifted =
        contingency_.can_shift_to(cycle) ? &contingency_.shifted(cycle, stamp, x0) : nullptr;
    if (keeps_shifted(solved, shifted)) return decided(PlanOutcome::Shifted, *shifted);
    // Braking from now on: nothing is left to shift until a new plan passes.
    return decided(PlanOutcome::SafeStop, contingency_.stop_from(cycle, stamp, x0));
  }
  // No prediction to check a fallback against (or no check): the contingency's
  // rule, as for a missed deadline.
  const messages::Plan& fallback = contingency_.shifted(cycle, stamp, x0);
  return decided(fallback.status == messages::PlanStatus::SafeStop ? PlanOutcome::SafeStop
                                                                   : PlanOutcome::Shifted,
                 fallback);
}

const messages::Plan& Car::fall_back(std::uint64_t cycle, std::int64_t world_stamp_ns,
                                     const std::optional<Eigen::Vector4d>& measured) {
  contingency_.follow(contingency_.shifted(cycle, world_stamp_ns, measured));
  return contingency_.plan();
}

const messages::Plan& Car::stop_without_state(std::uint64_t cycle, std::int64_t world_stamp_ns) {
  contingency_.follow(contingency_.stop_where_predicted(cycle, world_stamp_ns));
  return contingency_.plan();
}

std::string Car::describe_refusal(const CarDecision& decision, const SolvedPlan& solved) const {
  const game::GameDefinition& def = definition();
  switch (decision.refusal) {
    case CarDecision::Refusal::None: return {};
    case CarDecision::Refusal::NotFinite: return "the solve returned non-finite inputs or states";
    case CarDecision::Refusal::Status:
      return options_.acceptance == PlanAcceptance::Checked
                 ? "the plan was refused: the solve ended " +
                       std::string(solver::to_string(solved.stats.status))
                 : "the solve did not converge: " +
                       std::string(solver::to_string(solved.stats.status));
    case CarDecision::Refusal::Check: break;
  }
  const planning::PlanCheckResult& c = *solved.check;
  const auto name = [&](int v) {
    return v >= 0 ? def.vehicles[static_cast<std::size_t>(v)].name : std::string("?");
  };
  char figures[128];
  std::snprintf(figures, sizeof figures, "%.3f m apart at %.2f s%s (margin %.2f m)", c.min_distance,
                c.time_s, c.while_braking ? ", braking after the plan" : "", options_.check.margin);
  return "the plan failed the independent check: " + name(c.vehicle_a) + " and " +
         name(c.vehicle_b) + " " + figures;
}

}  // namespace gpgstack::car
