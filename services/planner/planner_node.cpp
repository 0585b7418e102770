#include "planner_node.hpp"

#include "gpgstack/service/endpoint_figures.hpp"
#include "gpgstack/service/notifier.hpp"
#include "gpgstack/service/realtime_setup.hpp"
#include "gpgstack/transport/car_topics.hpp"
#include "gpgstack/transport/qos.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

namespace gpgstack::planner {
namespace {
using SteadyTime = std::chrono::steady_clock::time_point;
constexpr auto kPoll = std::chrono::milliseconds(20);

template <class T>
transport::Subscriber<T> subscriber(transport::Participant& p, const std::string& topic,
                                    const char* profile, spdlog::logger& log) {
  transport::SubscriberOptions<T> o;
  o.on_event = [&log](const transport::Event& e) {
    log.debug("event {} on '{}' ({})", transport::to_string(e.kind), e.topic, e.detail);
  };
  o.queue_depth = 4;
  return p.create_subscriber<T>(topic, transport::qos_profile(profile), std::move(o));
}

double ms(std::chrono::nanoseconds d) {
  return std::chrono::duration<double, std::milli>(d).count();
}
}  // namespace

PlannerNode::PlannerNode(const PlannerConfig& config, const scenario::Scenario& scenario,
                         transport::Participant& participant, const service::Clock& clock,
                         spdlog::logger& log, const sharing::ParameterBounds& bounds)
    : config_(config),
      clock_(clock),
      log_(log),
      bounds_(bounds),
      core_(scenario, scenario.autonomous_player(config.vehicle), config.belief, config.limits,
            config.unshared_belief, clock.stamp_now_ns()),
      worker_(core_, InjectedDelay{config.inject_solve_delay, config.inject_every}),
      states_(subscriber<messages::WorldState>(
          participant, transport::MessageTraits<messages::WorldState>::default_topic, "state",
          log)),
      // This car's learner's topic and this car's plan topic: under DDS Security
      // only this car's identity may write either (transport/car_topics.hpp).
      estimates_(subscriber<messages::ParameterEstimates>(
          participant,
          transport::car_topic<messages::ParameterEstimates>(
              core_.definition().vehicles[core_.vehicle()].name),
          "estimates", log)),
      plans_(participant.create_publisher<messages::Plan>(
          transport::car_topic<messages::Plan>(core_.definition().vehicles[core_.vehicle()].name),
          transport::qos_profile("plan"),
          [&log](const transport::Event& e) {
            // A match is one-sided for a while; the launcher waits for this side
            // too (the notified event) before it starts perception: the plan
            // topic is volatile.
            if (e.kind == transport::EventKind::Matched) {
              log.info("plan writer matched {} reader(s)", e.total_count);
              service::Notifier::instance().matched(true, e.topic, e.total_count);
            }
          })),
      telemetry_(participant.create_publisher<messages::Telemetry>(
          transport::MessageTraits<messages::Telemetry>::default_topic,
          transport::qos_profile("telemetry"))),
      figures_("planner/" + core_.definition().vehicles[core_.vehicle()].name),
      beliefs_(config_, participant, core_, bounds_, clock, log),
      inbox_(estimates_, core_, bounds_,
             {.max_stamp_skew = config.max_stamp_skew,
              .max_estimate_age = config.max_estimate_age,
              .wait_for_estimates = config.wait_for_estimates,
              .estimate_timeout = config.estimate_timeout},
             clock, log, counters_),
      intake_(core_.definition(), config.max_stamp_skew, clock, log, counters_),
      publish_margin_(config.publish_margin, config.deadline) {
  const auto& def = core_.definition();
  log_.info(
      "planning for vehicle '{}' (id {}) of scenario '{}': belief '{}', limits {}, deadline {} ms "
      "(margin {} ms), estimates: {}, plans accepted: {}",
      def.vehicles[core_.vehicle()].name, core_.vehicle(), scenario.name, config.belief,
      solver::to_string(config.limits), config.deadline.count(), config.publish_margin.count(),
      config.wait_for_estimates ? "wait for each cycle's" : "newest",
      car::kPlanAcceptanceNames.name(core_.car().options().acceptance));
  log_.info(
      "topics: reads '{}' (state) and '{}' (estimates); writes '{}' (plan) and '{}' (telemetry)",
      states_.topic(), estimates_.topic(), plans_.topic(), telemetry_.topic());
  if (config.inject_every > 0 && config.inject_solve_delay.count() > 0)
    log_.warn("injected delay: {} ms in the solve of every cycle k*{}-1 (test option)",
              config.inject_solve_delay.count(), config.inject_every);
  auto log_setup = [this](const service::SetupResult& r) {
    r.ok ? log_.info("{}", r.message) : log_.warn("{}", r.message);
  };
  if (config.lock_memory) log_setup(service::lock_memory());
  // SCHED_FIFO (realtime_priority) is set by main before the participant exists, so
  // that every thread, the solve thread and DDS's, inherits it.
  if (config.cpu >= 0)
    for (auto thread : {pthread_self(), worker_.native_handle()})
      log_setup(service::pin_to_cpu(thread, config.cpu));
  service::Notifier::instance().ready();
}

PlannerNode::~PlannerNode() = default;

void PlannerNode::publish(bool answers_a_state, std::string_view why) {
  const SteadyTime start = clock_.steady_now();
  core_.car().stamp_sent(clock_.stamp_now_ns());
  const messages::Plan& plan = core_.car().contingency().plan();
  if (const transport::WriteResult r = plans_.write(plan); !r)
    log_.error("cannot publish the plan of cycle {}: {}", plan.cycle, r.error);
  const std::chrono::nanoseconds took(clock_.steady_now() - start);
  publish_margin_.observe(took);
  if (took > std::chrono::milliseconds(10))
    log_.warn(
        "publishing the plan of cycle {} took {:.1f} ms (DDS write); the next solves keep "
        "{:.1f} ms for publishing",
        plan.cycle, ms(took), ms(publish_margin_.margin()));
  if (answers_a_state) {
    // The deadline is measured from the stamps, as the plan's consumers see it.
    const double latency_ms = static_cast<double>(plan.stamp_ns - plan.world_stamp_ns) * 1e-6;
    counters_.last_latency_ms = latency_ms;
    counters_.max_latency_ms = std::max(counters_.max_latency_ms, latency_ms);
    if (latency_ms > static_cast<double>(config_.deadline.count())) ++counters_.late;
  }
  switch (plan.status) {
    case messages::PlanStatus::Solved: ++counters_.solved; break;
    case messages::PlanStatus::FallbackShifted: ++counters_.shifted; break;
    case messages::PlanStatus::SafeStop: ++counters_.safe_stops; break;
    case messages::PlanStatus::Failed: break;
  }
  service::Notifier::instance().plan(plan.cycle, messages::to_string(plan.status), why);
}

void PlannerNode::answer(const messages::WorldState& world, SteadyTime arrival) {
  ++counters_.cycles;
  const bool realtime = config_.limits == solver::LimitMode::Realtime;
  const std::chrono::nanoseconds age(clock_.stamp_now_ns() - world.stamp_ns);
  const SteadyTime answered = clock_.steady_now();
  const SteadyTime solve_until =
      arrival + std::chrono::nanoseconds(config_.deadline) - age - publish_margin_.margin();
  const Eigen::Vector4d measured = job_.state.states[static_cast<std::size_t>(core_.vehicle())];
  // job_.state was filled by the intake; every other field is set here (the job
  // comes back from the worker holding an older job's storage).
  job_.cycle = world.cycle;
  job_.world_stamp_ns = world.stamp_ns;
  beliefs_.prepare(world.cycle, job_);
  job_.estimates = inbox_.take();
  job_.budget.reset();
  if (realtime) job_.budget = solve_until - clock_.steady_now();
  worker_.submit(job_);
  bool ready = false;
  if (realtime) {
    ready = worker_.wait(world.cycle, solve_until, result_);
  } else {
    // No deadline: wait for the solve, whatever it takes, in slices.
    while (!ready) ready = worker_.wait(world.cycle, clock_.steady_now() + kPoll, result_);
  }
  if (ready) {
    counters_.last_solve_ms = result_.seconds * 1e3;
    counters_.max_solve_ms = std::max(counters_.max_solve_ms, counters_.last_solve_ms);
    counters_.last_iterations = result_.solved.plan.solver.inner_iterations;
    if (!result_.estimate_error.empty()) {
      ++counters_.estimates_refused;
      log_.warn("refused the learner's estimate: {}", result_.estimate_error);
    }
  }
  car::Car& car = core_.car();
  if (ready && result_.error.empty()) {
    // The car decides: the solved plan if its acceptance takes it, else its
    // fallback (car::Car: the plan followed shifted on, or braking).
    const car::CarDecision& d = car.decide(result_.solved);
    if (d.outcome != car::PlanOutcome::Applied) {
      ++counters_.failed_solves;
      log_.warn("cycle {}: {}: publishing the fallback", world.cycle,
                car.describe_refusal(d, result_.solved));
    }
    using Refusal = car::CarDecision::Refusal;
    publish(true, d.refusal == Refusal::None     ? "none"
                  : d.refusal == Refusal::Check  ? "check"
                  : d.refusal == Refusal::Status ? "status"
                                                 : "not_finite");
    // Where a cycle's time goes, for latency work (--log-level debug).
    log_.debug(
        "cycle {}: state {:.2f} ms old on arrival, solve thread started {:.2f} ms after it, "
        "solver {:.2f} ms of {:.2f} ms on the solve thread, published {:.2f} ms after the stamp",
        world.cycle, ms(age - (answered - arrival)), ms(result_.started - arrival),
        result_.solved.plan.solver.solve_time_ms, result_.seconds * 1e3,
        static_cast<double>(d.plan->stamp_ns - world.stamp_ns) * 1e-6);
    return;
  }
  if (!ready) {
    ++counters_.deadline_misses;
    log_.warn(
        "cycle {}: the solve missed its deadline ({} ms after the state): publishing the fallback",
        world.cycle, config_.deadline.count());
  } else {
    ++counters_.failed_solves;
    log_.warn("cycle {}: {}: publishing the fallback", world.cycle, result_.error);
  }
  // The late solve's plan is dropped: the car follows its contingency's.
  car.fall_back(world.cycle, world.stamp_ns, measured);
  publish(true, ready ? "invalid" : "late");
}

void PlannerNode::publish_safe_stop_for_missing_state() {
  car::Car& car = core_.car();
  if (!intake_.last_stamp_ns() || !car.contingency().has_plan()) return;
  ++counters_.state_timeouts;
  ++counters_.cycles;
  const std::uint64_t last_cycle = car.contingency().plan().cycle;
  log_.warn("no valid world state for {} ms after cycle {}: publishing a safe stop",
            config_.state_timeout.count(), last_cycle);
  // Not a late answer: there was no question. Counted as a state timeout instead.
  car.stop_without_state(last_cycle + 1, *intake_.last_stamp_ns());
  publish(false, "no_state");
}

void PlannerNode::report() {
  counters_.injected_delays = worker_.injected();
  const PlannerCounters& c = counters_;
  service::set_figures(figures_, c, kPlannerCounters, kPlannerGauges);
  service::report_reader(figures_, states_);
  service::report_reader(figures_, estimates_);
  service::report_writer(figures_, plans_);
  // Plans of a new cycle (solved, shifted, safe stop), resends not counted: a
  // resend may replace its unacknowledged predecessor in the keep-last-1 history.
  figures_.set("plans_published", static_cast<double>(c.solved + c.shifted + c.safe_stops));
  beliefs_.report(figures_);
  // Per player of the last plan: where its parameters came from, and their age.
  if (const messages::Plan* last = last_plan())
    for (const messages::PredictedTrajectory& p : last->predictions) {
      const std::string& name =
          core_.definition().vehicles[static_cast<std::size_t>(p.vehicle_id)].name;
      figures_.set("parameter_source/" + name, static_cast<double>(p.parameter_source));
      figures_.set("parameter_age_ms/" + name, p.parameter_age_s * 1e3);
    }
  if (const transport::WriteResult r = telemetry_.write(figures_.message(clock_.stamp_now_ns()));
      !r)
    log_.warn("cannot publish telemetry: {}", r.error);
}

void PlannerNode::run(const service::StopFlag& stop) {
  std::uint64_t reported_at = 0;
  beliefs_.wait_for_all(stop, counters_);
  while (!stop.stop_requested()) {
    std::optional<messages::WorldState> world = states_.take(kPoll);
    beliefs_.poll();
    // Only the newest state counts: older ones still queued (a planner that was
    // stopped or starved) would each be answered too late.
    while (world) {
      std::optional<messages::WorldState> newer = states_.take();
      if (!newer) break;
      ++counters_.skipped_states;
      world = std::move(newer);
    }
    if (!world) {
      if (config_.limits == solver::LimitMode::Realtime && !safe_stop_for_gap_ &&
          intake_.silent_for(config_.state_timeout)) {
        publish_safe_stop_for_missing_state();
        safe_stop_for_gap_ = true;
      }
      continue;
    }
    const SteadyTime now = clock_.steady_now();
    switch (intake_.take(*world, core_.car(), job_.state)) {
      case WorldStateIntake::Action::Refused:
      case WorldStateIntake::Action::Stale: continue;
      case WorldStateIntake::Action::Repeated:
        // The plan may have been lost: it is sent again.
        core_.car().stamp_sent(clock_.stamp_now_ns());
        (void)plans_.write(core_.car().contingency().plan());
        continue;
      case WorldStateIntake::Action::Answer: break;
    }
    intake_.answering(*world, now);
    safe_stop_for_gap_ = false;
    inbox_.collect(world->cycle, stop);
    if (stop.stop_requested()) break;
    answer(*world, now);
    if (counters_.cycles >= reported_at + static_cast<std::uint64_t>(config_.telemetry_every)) {
      report();
      reported_at = counters_.cycles;
    }
  }
  report();
  const PlannerCounters& c = counters_;
  log_.info(
      "stopped after {} cycles: {} solved, {} shifted, {} safe stops, {} late, {} deadline misses, "
      "{} injected delays, {} invalid states",
      c.cycles, c.solved, c.shifted, c.safe_stops, c.late, c.deadline_misses, c.injected_delays,
      c.invalid_states);
}

}  // namespace gpgstack::planner
