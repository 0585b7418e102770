#include "planner_node.hpp"

#include "gpgstack/sharing/parameter_version.hpp"

#include "gpgstack/conversions/game_messages.hpp"
#include "gpgstack/conversions/plan_fallback.hpp"
#include "gpgstack/service/endpoint_figures.hpp"
#include "gpgstack/service/realtime_setup.hpp"
#include "gpgstack/service/world_state_order.hpp"
#include "gpgstack/transport/car_topics.hpp"
#include "gpgstack/transport/log_rate.hpp"
#include "gpgstack/transport/qos.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <thread>

namespace gpgstack::planner {
namespace {
using SteadyTime = std::chrono::steady_clock::time_point;
using Ms = std::chrono::duration<double, std::milli>;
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
}  // namespace

PlannerNode::PlannerNode(const PlannerConfig& config, const scenario::Scenario& scenario,
                         transport::Participant& participant, const service::Clock& clock,
                         spdlog::logger& log, const sharing::ParameterBounds& bounds)
    : config_(config),
      clock_(clock),
      log_(log),
      core_(scenario, scenario.autonomous_player(config.vehicle), config.belief, config.limits,
            config.unshared_belief, clock.stamp_now_ns()),
      fallback_(core_.definition(), core_.vehicle()),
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
            // A match is one-sided for a while; deploy/launch.sh waits for this
            // side too before it starts perception (the plan topic is volatile).
            if (e.kind == transport::EventKind::Matched)
              log.info("plan writer matched {} reader(s)", e.total_count);
          })),
      telemetry_(participant.create_publisher<messages::Telemetry>(
          transport::MessageTraits<messages::Telemetry>::default_topic,
          transport::qos_profile("telemetry"))),
      figures_("planner/" + core_.definition().vehicles[core_.vehicle()].name),
      own_theta_(core_.parameters()),
      version_in_use_(core_.definition().vehicles.size(), 0),
      publish_margin_(config.publish_margin, config.deadline),
      bounds_(bounds) {
  const auto& def = core_.definition();
  if (config.sharing)
    sharing_.emplace(participant, def, core_.vehicle(), own_theta_,
                     service::SharedParametersLinkOptions{.publish_own = true,
                                                          .read_own = false,
                                                          .validity = config.sharing_validity,
                                                          .period = config.sharing_period,
                                                          .bounds = bounds,
                                                          .start_ns = clock.stamp_now_ns()},
                     log);
  else
    log_.info("vehicle-to-vehicle sharing off: the other autonomous cars are learned like humans");
  if (config.change_cycle >= 0) {
    change_index_ = def.parameter_index(core_.vehicle(), config.change_parameter);
    if (change_index_ < 0)
      throw std::invalid_argument("--change-own-parameter: '" + config.change_parameter +
                                  "' is not a parameter of '" + def.vehicles[core_.vehicle()].name +
                                  "'");
    log_.warn("test option: own parameter '{}' becomes {} at cycle {}", config.change_parameter,
              config.change_value, config.change_cycle);
  }
  log_.info(
      "planning for vehicle '{}' (id {}) of scenario '{}': belief '{}', limits {}, deadline {} ms "
      "(margin {} ms), estimates: {}",
      def.vehicles[core_.vehicle()].name, core_.vehicle(), scenario.name, config.belief,
      solver::to_string(config.limits), config.deadline.count(), config.publish_margin.count(),
      config.wait_for_estimates ? "wait for each cycle's" : "newest");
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
}

PlannerNode::~PlannerNode() = default;

bool PlannerNode::check_world(const messages::WorldState& world, conversions::GameState& state) {
  const std::int64_t now = clock_.stamp_now_ns();
  const std::int64_t skew = std::chrono::nanoseconds(config_.max_stamp_skew).count();
  if (world.stamp_ns > now + skew || world.stamp_ns < now - skew) {
    if (++counters_.invalid_states; transport::worth_logging(counters_.invalid_states))
      log_.warn(
          "refused world state of cycle {}: its stamp is {:.3f} s from this clock (limit {} ms)",
          world.cycle, static_cast<double>(world.stamp_ns - now) * 1e-9,
          config_.max_stamp_skew.count());
    return false;
  }
  try {
    conversions::from_world_state(core_.definition(), world, state);  // reuses its storage
  } catch (const std::invalid_argument& e) {
    if (++counters_.invalid_states; transport::worth_logging(counters_.invalid_states))
      log_.warn("refused world state of cycle {}: {} ({} so far)", world.cycle, e.what(),
                counters_.invalid_states);
    return false;
  }
  return true;
}

std::string PlannerNode::estimate_problem(const messages::ParameterEstimates& e) const {
  const std::int64_t ahead = e.stamp_ns - clock_.stamp_now_ns();
  if (ahead > std::chrono::nanoseconds(config_.max_stamp_skew).count())
    return fmt::format("stamped {:.3f} s ahead of this clock (limit {} ms)",
                       static_cast<double>(ahead) * 1e-9, config_.max_stamp_skew.count());
  if (-ahead > std::chrono::nanoseconds(config_.max_estimate_age).count())
    return fmt::format("stamped {:.3f} s ago (limit {} ms)", static_cast<double>(-ahead) * 1e-9,
                       config_.max_estimate_age.count());
  if (std::string why = core_.beliefs().estimates_problem(e); !why.empty()) return why;
  return bounds_.violation(e);
}

void PlannerNode::collect_estimates(std::uint64_t cycle, const service::StopFlag& stop) {
  // Only the newest estimate of this car's own learner counts: the solve thread
  // applies it with the next job. The topic is this car's (its learner's alone),
  // so an estimate with another estimator's id on it is from the wrong sender.
  const auto keep = [this](std::optional<messages::ParameterEstimates>& e) {
    if (!e) return;
    if (e->estimator_id != core_.vehicle()) {
      if (++counters_.estimates_wrong_sender;
          transport::worth_logging(counters_.estimates_wrong_sender))
        log_.warn(
            "refused an estimate of estimator {} on this car's topic '{}': only this car's "
            "learner (id {}) writes it ({} so far)",
            e->estimator_id, estimates_.topic(), core_.vehicle(), counters_.estimates_wrong_sender);
      return;
    }
    // A refused estimate leaves the newest good one pending: a flood of bad ones
    // from a faulty or hostile writer cannot displace the learner's.
    if (const std::string why = estimate_problem(*e); why.empty()) {
      pending_estimates_ = std::move(e);
    } else if (++counters_.estimates_refused;
               transport::worth_logging(counters_.estimates_refused)) {
      log_.warn("refused an estimate of cycle {}: {} ({} so far)", e->cycle, why,
                counters_.estimates_refused);
    }
  };
  while (std::optional<messages::ParameterEstimates> e = estimates_.take()) keep(e);
  if (!config_.wait_for_estimates) return;
  const SteadyTime until = clock_.steady_now() + config_.estimate_timeout;
  while (!(pending_estimates_ && pending_estimates_->cycle >= cycle) && !stop.stop_requested()) {
    if (clock_.steady_now() >= until) {
      ++counters_.estimate_timeouts;
      log_.warn("no estimate for cycle {} within {} ms: solving with the newest one", cycle,
                config_.estimate_timeout.count());
      return;
    }
    std::optional<messages::ParameterEstimates> e = estimates_.take(kPoll);
    keep(e);
  }
}

void PlannerNode::wait_for_shared(const service::StopFlag& stop) {
  if (sharing_ && config_.wait_for_shared &&
      !sharing_->wait_for_all(config_.shared_timeout, stop, clock_) && !stop.stop_requested())
    ++counters_.shared_timeouts;
}

void PlannerNode::prepare_beliefs(std::uint64_t cycle) {
  job_.own_change.reset();
  job_.shared_count = 0;
  if (change_index_ >= 0 && cycle == static_cast<std::uint64_t>(config_.change_cycle)) {
    own_theta_[static_cast<std::size_t>(change_index_)] = config_.change_value;
    job_.own_change = std::pair{change_index_, config_.change_value};
    if (sharing_) sharing_->change_own(own_theta_, clock_.stamp_now_ns());
    log_.info("cycle {}: own parameter '{}' is now {}", cycle, config_.change_parameter,
              config_.change_value);
  }
  if (!sharing_) return;
  const std::int64_t now = clock_.stamp_now_ns();
  sharing_->poll(now);
  job_.shared_count = sharing_->valid(job_.shared, now);
  for (std::size_t i = 0; i < job_.shared_count; ++i) {
    const messages::VehicleParameters& m = job_.shared[i];
    std::uint64_t& used = version_in_use_[static_cast<std::size_t>(m.vehicle_id)];
    if (m.version != used)
      log_.info("cycle {}: solving with the shared parameters of '{}', version {} ({:.2f} ms old)",
                cycle, core_.definition().vehicles[static_cast<std::size_t>(m.vehicle_id)].name,
                sharing::version_text(m.version), static_cast<double>(now - m.stamp_ns) * 1e-6);
    used = m.version;
  }
}

void PlannerNode::publish(messages::Plan& plan, bool answers_a_state) {
  const SteadyTime start = clock_.steady_now();
  plan.stamp_ns = clock_.stamp_now_ns();
  if (const transport::WriteResult r = plans_.write(plan); !r)
    log_.error("cannot publish the plan of cycle {}: {}", plan.cycle, r.error);
  const std::chrono::nanoseconds took(clock_.steady_now() - start);
  publish_margin_.observe(took);
  if (took > std::chrono::milliseconds(10))
    log_.warn(
        "publishing the plan of cycle {} took {:.1f} ms (DDS write); the next solves keep "
        "{:.1f} ms for publishing",
        plan.cycle, std::chrono::duration<double, std::milli>(took).count(),
        std::chrono::duration<double, std::milli>(publish_margin_.margin()).count());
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
  fallback_.published(plan);
}

void PlannerNode::answer(const messages::WorldState& world, SteadyTime arrival) {
  ++counters_.cycles;
  const bool realtime = config_.limits == solver::LimitMode::Realtime;
  const std::chrono::nanoseconds age(clock_.stamp_now_ns() - world.stamp_ns);
  const SteadyTime answered = clock_.steady_now();
  const std::chrono::nanoseconds margin = publish_margin_.margin();
  const SteadyTime solve_until =
      arrival + std::chrono::nanoseconds(config_.deadline) - age - margin;
  const Eigen::Vector4d measured = job_.state.states[static_cast<std::size_t>(core_.vehicle())];
  // job_.state was filled by check_world; every other field is set here (the job
  // comes back from the worker holding an older job's storage).
  job_.cycle = world.cycle;
  job_.world_stamp_ns = world.stamp_ns;
  prepare_beliefs(world.cycle);
  job_.estimates = std::move(pending_estimates_);
  pending_estimates_.reset();
  job_.budget.reset();
  job_.forget_applied_plan = std::exchange(forget_applied_plan_, false);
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
    counters_.last_iterations = result_.plan.solver.inner_iterations;
    if (!result_.estimate_error.empty()) {
      ++counters_.estimates_refused;
      log_.warn("refused the learner's estimate: {}", result_.estimate_error);
    }
  }
  if (ready && (result_.usable || (!realtime && !result_.refused))) {
    // Deterministic runs publish what the solver returned, converged or not, unless
    // the plan gate refused it: the one-process reference does the same.
    publish(result_.plan, true);
    if (log_.should_log(spdlog::level::debug)) {
      const auto ms = [](auto d) { return std::chrono::duration<double, std::milli>(d).count(); };
      // Where a cycle's time goes, for latency work (--log-level debug).
      log_.debug(
          "cycle {}: state {:.2f} ms old on arrival, solve thread started {:.2f} ms after it, "
          "solver {:.2f} ms of {:.2f} ms on the solve thread, published {:.2f} ms after the stamp",
          world.cycle, ms(age - (answered - arrival)), ms(result_.started - arrival),
          result_.plan.solver.solve_time_ms, result_.seconds * 1e3,
          static_cast<double>(result_.plan.stamp_ns - world.stamp_ns) * 1e-6);
    }
    return;
  }
  if (!ready) {
    ++counters_.deadline_misses;
    forget_applied_plan_ = true;  // the late solve's plan is not what the car gets
    log_.warn(
        "cycle {}: the solve missed its deadline ({} ms after the state): publishing the fallback",
        world.cycle, config_.deadline.count());
  } else {
    ++counters_.failed_solves;
    log_.warn("cycle {}: {}: publishing the fallback", world.cycle, result_.reason);
  }
  // The gate chose braking over the shifted plan: a safe stop from the state now.
  if (ready && result_.refused && result_.fallback == planning::PlanOutcome::SafeStop) {
    publish(fallback_.stop_from(world.cycle, world.stamp_ns, measured), true);
    return;
  }
  publish(fallback_.next(world.cycle, world.stamp_ns, measured), true);
}

void PlannerNode::publish_safe_stop_for_missing_state() {
  if (!last_world_stamp_ns_ || !fallback_.has_plan()) return;
  ++counters_.state_timeouts;
  ++counters_.cycles;
  log_.warn("no valid world state for {} ms after cycle {}: publishing a safe stop",
            config_.state_timeout.count(), fallback_.last().cycle);
  // Not a late answer: there was no question. Counted as a state timeout instead.
  publish(fallback_.stop(fallback_.last().cycle + 1, *last_world_stamp_ns_), false);
  forget_applied_plan_ = true;
}

void PlannerNode::report() {
  counters_.injected_delays = worker_.injected();
  const PlannerCounters& c = counters_;
  figures_.set("cycles", static_cast<double>(c.cycles));
  figures_.set("plans_solved", static_cast<double>(c.solved));
  figures_.set("plans_shifted", static_cast<double>(c.shifted));
  figures_.set("plans_safe_stop", static_cast<double>(c.safe_stops));
  figures_.set("plans_late", static_cast<double>(c.late));
  figures_.set("deadline_misses", static_cast<double>(c.deadline_misses));
  figures_.set("failed_solves", static_cast<double>(c.failed_solves));
  figures_.set("injected_delays", static_cast<double>(c.injected_delays));
  figures_.set("invalid_states", static_cast<double>(c.invalid_states));
  figures_.set("stale_states", static_cast<double>(c.stale_states));
  figures_.set("skipped_states", static_cast<double>(c.skipped_states));
  figures_.set("repeated_states", static_cast<double>(c.repeated_states));
  figures_.set("new_runs", static_cast<double>(c.new_runs));
  figures_.set("state_timeouts", static_cast<double>(c.state_timeouts));
  figures_.set("estimates_refused", static_cast<double>(c.estimates_refused));
  figures_.set("estimate_timeouts", static_cast<double>(c.estimate_timeouts));
  figures_.set("estimates_wrong_sender", static_cast<double>(c.estimates_wrong_sender));
  figures_.set("solve_ms", c.last_solve_ms);
  figures_.set("solve_ms_max", c.max_solve_ms);
  figures_.set("inner_iterations", c.last_iterations);
  figures_.set("plan_latency_ms", c.last_latency_ms);
  figures_.set("plan_latency_ms_max", c.max_latency_ms);
  figures_.set("shared_timeouts", static_cast<double>(c.shared_timeouts));
  service::report_reader(figures_, states_);
  service::report_reader(figures_, estimates_);
  service::report_writer(figures_, plans_);
  // Plans of a new cycle (solved, shifted, safe stop), resends not counted: a
  // resend may replace its unacknowledged predecessor in the keep-last-1 history.
  figures_.set("plans_published", static_cast<double>(c.solved + c.shifted + c.safe_stops));
  if (sharing_) sharing_->report(figures_);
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
  wait_for_shared(stop);
  while (!stop.stop_requested()) {
    std::optional<messages::WorldState> world = states_.take(kPoll);
    if (sharing_) sharing_->poll(clock_.stamp_now_ns());
    // Only the newest state counts: older ones still queued (a planner that was
    // stopped or starved) would each be answered too late.
    while (world) {
      std::optional<messages::WorldState> newer = states_.take();
      if (!newer) break;
      ++counters_.skipped_states;
      world = std::move(newer);
    }
    const SteadyTime now = clock_.steady_now();
    if (!world) {
      const bool gap = last_world_stamp_ns_ && now - last_world_arrival_ > config_.state_timeout;
      if (config_.limits == solver::LimitMode::Realtime && gap && !safe_stop_for_gap_) {
        publish_safe_stop_for_missing_state();
        safe_stop_for_gap_ = true;
      }
      continue;
    }
    if (!check_world(*world, job_.state)) continue;
    if (fallback_.has_plan() && last_world_stamp_ns_ &&
        service::order_of(world->cycle, world->stamp_ns,
                          service::LastState{fallback_.last().cycle, *last_world_stamp_ns_}) ==
            service::StateOrder::NewRun) {
      // Perception started again from cycle 0: the last plan belongs to the old
      // run, so there is nothing to shift or resend; this state is answered anew.
      ++counters_.new_runs;
      log_.info(
          "world state of cycle {} after cycle {}, stamped later: a new run (perception "
          "restarted)",
          world->cycle, fallback_.last().cycle);
      fallback_.forget();
      forget_applied_plan_ = true;
    }
    const messages::Plan& last = fallback_.last();
    if (fallback_.has_plan() && world->cycle == last.cycle) {
      // Perception sends a world state again until every planner has answered it
      // (lockstep): the plan may have been lost, so it is sent again.
      ++counters_.repeated_states;
      resend_ = last;  // reuses its storage
      resend_.stamp_ns = clock_.stamp_now_ns();
      (void)plans_.write(resend_);
      continue;
    }
    if (fallback_.has_plan() && world->cycle < last.cycle) {
      ++counters_.stale_states;
      continue;
    }
    last_world_stamp_ns_ = world->stamp_ns;
    last_world_arrival_ = now;
    safe_stop_for_gap_ = false;
    collect_estimates(world->cycle, stop);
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
