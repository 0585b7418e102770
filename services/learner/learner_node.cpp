#include "learner_node.hpp"

#include "gpgstack/conversions/game_messages.hpp"
#include "gpgstack/conversions/plan_messages.hpp"
#include "gpgstack/service/endpoint_figures.hpp"
#include "gpgstack/service/notifier.hpp"
#include "gpgstack/service/world_state_order.hpp"
#include "gpgstack/simulation/closed_loop.hpp"
#include "gpgstack/transport/car_topics.hpp"
#include "gpgstack/transport/log_rate.hpp"
#include "gpgstack/transport/qos.hpp"

#include "gpgstack/sharing/own_parameters.hpp"

#include <algorithm>
#include <thread>

namespace gpgstack::learner {
LearnerNode::LearnerNode(const LearnerConfig& config, const scenario::Scenario& scenario,
                         transport::Participant& participant, const service::Clock& clock,
                         spdlog::logger& log, const sharing::ParameterBounds& bounds)
    : config_(config),
      scenario_(scenario),
      clock_(clock),
      log_(log),
      learner_(simulation::with_limit_mode(scenario, config.limits),
               scenario.autonomous_player(config.vehicle),
               scenario.beliefs_of(scenario.autonomous_player(config.vehicle), config.belief,
                                   config.unshared_belief),
               {.solver = solver::with_limit_mode(scenario.solver, config.limits)}),
      states_(participant.create_subscriber<messages::WorldState>(
          transport::MessageTraits<messages::WorldState>::default_topic,
          transport::qos_profile("state"), {.on_event = {}, .on_message = {}, .queue_depth = 8})),
      // This car's estimates topic: under DDS Security only this car's identity
      // may write it (transport/car_topics.hpp).
      estimates_(participant.create_publisher<messages::ParameterEstimates>(
          transport::car_topic<messages::ParameterEstimates>(
              scenario.game.vehicles[learner_.vehicle()].name),
          transport::qos_profile("estimates"))),
      telemetry_(participant.create_publisher<messages::Telemetry>(
          transport::MessageTraits<messages::Telemetry>::default_topic,
          transport::qos_profile("telemetry"))),
      figures_("learner/" + scenario.game.vehicles[learner_.vehicle()].name) {
  estimate_.estimator_id = learner_.vehicle();
  if (config.sharing)
    sharing_.emplace(
        participant, scenario.game, learner_.vehicle(), learner_.theta(),
        service::SharedParametersLinkOptions{
            .publish_own = false, .read_own = true, .validity = {}, .period = {}, .bounds = bounds},
        log);
  for (int p : scenario.game.players)
    if (p != learner_.vehicle() && scenario.is_autonomous_player(p)) unshared_.push_back(p);
  learner_.set_learned(scenario.learned_for(learner_.vehicle(), unshared_));
  log_.info(
      "learning for vehicle '{}' (id {}) of scenario '{}': initial belief '{}', {} learned "
      "parameters from {} observations, limits {}",
      scenario.game.vehicles[learner_.vehicle()].name, learner_.vehicle(), scenario.name,
      config.belief, learner_.learned().size(), scenario.learning->problem.observations,
      solver::to_string(config.limits));
  log_.info("topics: reads '{}' (state); writes '{}' (estimates) and '{}' (telemetry)",
            states_.topic(), estimates_.topic(), telemetry_.topic());
  service::Notifier::instance().ready();
}

void LearnerNode::refresh_beliefs() {
  if (!sharing_) return;  // every other car is learned, always
  const std::int64_t now = clock_.stamp_now_ns();
  sharing_->poll(now);
  std::vector<int> unshared;
  for (int v : sharing_->table().others())
    if (!sharing_->table().valid(v, now)) unshared.push_back(v);
  if (unshared != unshared_) {
    unshared_ = std::move(unshared);
    learner_.set_learned(scenario_.learned_for(learner_.vehicle(), unshared_));
    ++counters_.learned_set_changes;
    std::string names;
    for (int v : unshared_)
      names += " '" + scenario_.game.vehicles[static_cast<std::size_t>(v)].name + "'";
    log_.info("learning {} parameters now; cars without valid shared parameters:{}",
              learner_.learned().size(), names.empty() ? " none" : names);
  }
  theta_ = learner_.theta();
  bool changed = sharing_->table().apply(theta_, now);
  if (const messages::VehicleParameters* own = sharing_->own_received();
      own && sharing::game_mismatch(scenario_.game, *own).empty())
    changed = sharing::write_cost_weights(scenario_.game, *own, theta_) || changed;
  if (changed) learner_.set_parameters(theta_);
}

void LearnerNode::observe(const messages::WorldState& world) {
  const std::int64_t now = clock_.stamp_now_ns();
  const std::int64_t skew = std::chrono::nanoseconds(config_.max_stamp_skew).count();
  if (world.stamp_ns > now + skew || world.stamp_ns < now - skew) {
    if (++counters_.invalid_states; transport::worth_logging(counters_.invalid_states))
      log_.warn(
          "refused world state of cycle {}: its stamp is {:.3f} s from this clock (limit {} ms; "
          "{} so far)",
          world.cycle, static_cast<double>(world.stamp_ns - now) * 1e-9,
          config_.max_stamp_skew.count(), counters_.invalid_states);
    return;
  }
  conversions::GameState state;
  try {
    state = conversions::from_world_state(scenario_.game, world);
  } catch (const std::invalid_argument& e) {
    if (++counters_.invalid_states; transport::worth_logging(counters_.invalid_states))
      log_.warn("refused world state of cycle {}: {} ({} so far)", world.cycle, e.what(),
                counters_.invalid_states);
    return;
  }
  const service::StateOrder order = service::order_of(
      world.cycle, world.stamp_ns,
      last_cycle_ ? std::optional(service::LastState{*last_cycle_, last_stamp_ns_}) : std::nullopt);
  if (order == service::StateOrder::NewRun) {
    // Perception started again from cycle 0: the pending observation belongs to
    // the old run. The estimates are kept: the drivers are the same.
    ++counters_.new_runs;
    log_.info(
        "world state of cycle {} after cycle {}, stamped later: a new run (perception "
        "restarted)",
        world.cycle, *last_cycle_);
    service::Notifier::instance().event("new-run " + std::to_string(world.cycle));
    learner_.drop_pending();
    last_cycle_.reset();
  } else if (order == service::StateOrder::Repeat || order == service::StateOrder::Stale) {
    // Lockstep perception repeats a state until the planners answer: the planner
    // may be waiting for this cycle's estimate, so it is sent again.
    ++counters_.repeated;
    if (order == service::StateOrder::Repeat) (void)estimates_.write(estimate_);
    return;
  }
  ++counters_.observed;
  if (learner_.has_pending() && last_cycle_ && world.cycle != *last_cycle_ + 1) {
    ++counters_.gaps;
    log_.warn("missed the world states between cycles {} and {}: that observation is dropped",
              *last_cycle_, world.cycle);
    learner_.drop_pending();
  }
  last_cycle_ = world.cycle;
  last_stamp_ns_ = world.stamp_ns;
  if (learner_.has_pending()) {
    const simulation::ShadowBeliefLearner::Update& u = learner_.learn(state.last_inputs);
    counters_.last_update_ms = u.seconds * 1e3;
    counters_.max_update_ms = std::max(counters_.max_update_ms, counters_.last_update_ms);
    counters_.last_residual = u.learner.residual;
    if (u.learner.updated) ++counters_.updates;
    if (!u.accepted) {
      if (++counters_.kept; transport::worth_logging(counters_.kept))
        log_.warn("cycle {}: {} ({} kept so far)", world.cycle, u.rejected, counters_.kept);
    }
    estimate_.learner.solve_time_ms = u.seconds * 1e3;
    estimate_.learner.outer_iterations = u.learner.stats.outer_iterations;
    estimate_.learner.inner_iterations = u.learner.stats.inner.iterations;
    estimate_.learner.residual = std::isfinite(u.learner.residual) ? u.learner.residual : 0.0;
    estimate_.learner.solver_status = static_cast<int>(u.learner.stats.status);
  }
  conversions::fill_estimates(scenario_.game, learner_.theta(), learner_.learned(), estimate_);
  estimate_.cycle = world.cycle;
  estimate_.world_stamp_ns = world.stamp_ns;
  estimate_.stamp_ns = clock_.stamp_now_ns();
  if (const transport::WriteResult r = estimates_.write(estimate_); !r)
    log_.error("cannot publish the estimate of cycle {}: {}", world.cycle, r.error);
  else
    ++counters_.published;
  refresh_beliefs();
  learner_.shadow_solve(state.states);
}

void LearnerNode::report() {
  figures_.set("observed", static_cast<double>(counters_.observed));
  figures_.set("updates", static_cast<double>(counters_.updates));
  figures_.set("updates_kept_previous", static_cast<double>(counters_.kept));
  figures_.set("invalid_states", static_cast<double>(counters_.invalid_states));
  figures_.set("missed_states", static_cast<double>(counters_.gaps));
  figures_.set("repeated_states", static_cast<double>(counters_.repeated));
  figures_.set("new_runs", static_cast<double>(counters_.new_runs));
  figures_.set("update_ms", counters_.last_update_ms);
  figures_.set("update_ms_max", counters_.max_update_ms);
  figures_.set("residual", counters_.last_residual);
  figures_.set("learned_parameters", static_cast<double>(learner_.learned().size()));
  figures_.set("learned_set_changes", static_cast<double>(counters_.learned_set_changes));
  figures_.set("shared_timeouts", static_cast<double>(counters_.shared_timeouts));
  service::report_reader(figures_, states_);
  service::report_writer(figures_, estimates_);
  // New cycles only: a resend (lockstep) may replace its unacknowledged
  // predecessor in the keep-last-1 history, which is no loss.
  figures_.set("estimates_published", static_cast<double>(counters_.published));
  if (sharing_) sharing_->report(figures_);
  (void)telemetry_.write(figures_.message(clock_.stamp_now_ns()));
}

void LearnerNode::run(const service::StopFlag& stop) {
  if (sharing_ && config_.wait_for_shared &&
      !sharing_->wait_for_all(config_.shared_timeout, stop, clock_) && !stop.stop_requested())
    ++counters_.shared_timeouts;
  while (!stop.stop_requested()) {
    if (std::optional<messages::WorldState> w = states_.take(std::chrono::milliseconds(20))) {
      const std::uint64_t observed = counters_.observed;
      observe(*w);
      // Every fifth new observation: repeats and refused states report nothing.
      if (counters_.observed != observed && counters_.observed % 5 == 0) report();
    }
  }
  report();
  log_.info("stopped after {} world states: {} updates, {} kept the previous estimate, {} invalid",
            counters_.observed, counters_.updates, counters_.kept, counters_.invalid_states);
}

}  // namespace gpgstack::learner
