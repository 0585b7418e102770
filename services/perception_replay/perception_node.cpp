#include "perception_node.hpp"

#include "gpgstack/conversions/game_messages.hpp"
#include "gpgstack/service/endpoint_figures.hpp"
#include "gpgstack/service/notifier.hpp"
#include "gpgstack/simulation/progress.hpp"
#include "gpgstack/transport/car_topics.hpp"
#include "gpgstack/transport/log_rate.hpp"
#include "gpgstack/transport/qos.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <thread>

namespace gpgstack::perception {
namespace {
using Steady = std::chrono::steady_clock;
constexpr auto kPoll = std::chrono::milliseconds(2);

}  // namespace

PerceptionNode::PerceptionNode(const PerceptionConfig& config, const scenario::Scenario& scenario,
                               transport::Participant& participant, const service::Clock& clock,
                               spdlog::logger& log, const std::string& record_out,
                               std::string result_out)
    : config_(config),
      scenario_(scenario),
      clock_(clock),
      log_(log),
      result_out_(std::move(result_out)),
      states_(participant.create_publisher<messages::WorldState>(
          transport::MessageTraits<messages::WorldState>::default_topic,
          transport::qos_profile("state"))),
      echo_(participant.create_subscriber<messages::WorldState>(
          transport::MessageTraits<messages::WorldState>::default_topic,
          transport::qos_profile("state"),
          {.on_event =
               [this](const transport::Event& e) {
                 if (e.kind == transport::EventKind::ForeignWriter &&
                     transport::worth_logging(static_cast<std::uint64_t>(e.total_count)))
                   log_.warn(
                       "a second source publishes world states on this domain ({}; {} so far): "
                       "not this process's, counted; the planners accept one source",
                       e.detail, e.total_count);
               },
           .on_message = {},
           .queue_depth = 64,
           .trust = transport::WriterTrust::only_writer(states_.guid())})),
      telemetry_(participant.create_publisher<messages::Telemetry>(
          transport::MessageTraits<messages::Telemetry>::default_topic,
          transport::qos_profile("telemetry"))),
      figures_("perception_replay") {
  for (int v : scenario.game.players)
    if (scenario.is_autonomous_player(v))
      plans_.push_back({v,
                        participant.create_subscriber<messages::Plan>(
                            transport::car_topic<messages::Plan>(scenario.game.vehicles[v].name),
                            transport::qos_profile("plan"),
                            {.on_event = {}, .on_message = {}, .queue_depth = 64}),
                        nullptr});
  if (config.source == Source::Simulation) {
    sim_ = std::make_unique<simulation::TrafficSimulation>(
        scenario, config.human,
        simulation::TrafficSimulationOptions{
            .planner = {.solver = solver::with_limit_mode(scenario.solver, config.limits)}});
    for (int v : sim_->autonomous_vehicles()) followers_.emplace_back(scenario.game, v);
    for (CarPlanReader& car : plans_)  // followers_ is complete: the pointers stay valid
      for (PlanFollower& f : followers_)
        if (f.vehicle() == car.vehicle) car.follower = &f;
    humans_ =
        std::make_unique<service::LowPriorityWorker>(config.simulation_nice, config.simulation_cpu);
    plan_humans_ = [this] {
      if (record_) record_->write({recording_->stamp_ns, states_.topic(), *recording_});
      const Steady::time_point start = clock_.steady_now();
      sim_->plan_humans();
      counters_.last_human_solve_ms =
          std::chrono::duration<double, std::milli>(clock_.steady_now() - start).count();
      counters_.max_human_solve_ms =
          std::max(counters_.max_human_solve_ms, counters_.last_human_solve_ms);
    };
    log_.info("human drivers simulated on their own thread: {}", humans_->setup());
  }
  if (!record_out.empty())
    record_ = std::make_unique<records::RecordWriter>(
        record_out,
        records::RecordHeader{.scenario = scenario.name, .writer = "perception_replay"});
  log_.info("source {}: scenario '{}', human '{}', clock {}, human solvers {}, {} steps of {} s{}",
            kSourceNames.name(config.source), scenario.name, config.human,
            kCycleClockNames.name(config.clock), solver::to_string(config.limits), steps(),
            scenario.game.ts, config.source == Source::Record ? ", file " + config.record_in : "");
  std::string plan_topics;
  for (const CarPlanReader& r : plans_)
    plan_topics += (plan_topics.empty() ? "'" : ", '") + r.reader.topic() + "'";
  log_.info("topics: writes '{}' (state) and '{}' (telemetry); reads the plans of {}",
            states_.topic(), telemetry_.topic(), plan_topics.empty() ? "no car" : plan_topics);
  for (const PlanFollower& f : followers_)
    log_.info("autonomous vehicle '{}' (id {}) follows the plans of its planner",
              scenario.game.vehicles[f.vehicle()].name, f.vehicle());
  service::Notifier::instance().ready();
}

PerceptionNode::~PerceptionNode() = default;

int PerceptionNode::steps() const {
  return config_.steps > 0 ? std::min(config_.steps, scenario_.steps) : scenario_.steps;
}

void PerceptionNode::publish(const messages::WorldState& world) {
  if (const transport::WriteResult r = states_.write(world); !r)
    log_.error("cannot publish the world state of cycle {}: {}", world.cycle, r.error);
}

void PerceptionNode::drain() {
  for (CarPlanReader& car : plans_)
    while (std::optional<messages::Plan> p = car.reader.take()) {
      if (p->vehicle_id != car.vehicle) {
        if (++counters_.plans_wrong_sender; transport::worth_logging(counters_.plans_wrong_sender))
          log_.warn(
              "refused a plan of vehicle {} on the topic of '{}' (id {}): only that car's "
              "planner writes it ({} so far)",
              p->vehicle_id, car.reader.topic(), car.vehicle, counters_.plans_wrong_sender);
        continue;
      }
      if (car.follower == nullptr) continue;  // a replayed record: nobody to drive
      const PlanRefusal r = car.follower->receive(*p, current_cycle_, clock_.stamp_now_ns());
      if (r == PlanRefusal::None) continue;
      const std::uint64_t refused = car.follower->counters().refused();
      if (transport::worth_logging(refused))
        log_.warn(
            "refused a plan for '{}' (cycle {}, world at cycle {}, stamp {:.3f} s from this "
            "clock): {} ({} refused so far)",
            scenario_.game.vehicles[car.vehicle].name, p->cycle, current_cycle_,
            static_cast<double>(p->stamp_ns - clock_.stamp_now_ns()) * 1e-9, to_string(r), refused);
    }
  while (echo_.take()) {
  }  // this process's own states: only foreign ones are of interest, and counted
  counters_.foreign_states = static_cast<std::uint64_t>(echo_.status().foreign);
}

bool PerceptionNode::all_answered(std::uint64_t cycle) const {
  for (const PlanFollower& f : followers_)
    if (!f.has_plan_for(cycle)) return false;
  return true;
}

void PerceptionNode::report(std::int64_t stamp) {
  figures_.set("cycles", static_cast<double>(counters_.cycles));
  figures_.set("lockstep_timeouts", static_cast<double>(counters_.lockstep_timeouts));
  figures_.set("episodes", static_cast<double>(counters_.episodes));
  figures_.set("foreign_world_states", static_cast<double>(counters_.foreign_states));
  figures_.set("plans_wrong_sender", static_cast<double>(counters_.plans_wrong_sender));
  figures_.set("human_solve_ms", counters_.last_human_solve_ms);
  figures_.set("human_solve_ms_max", counters_.max_human_solve_ms);
  const FollowerCounters applied = follower_totals();
  figures_.set("applied_from_plan", static_cast<double>(applied.from_plan));
  figures_.set("applied_from_shifted_plan", static_cast<double>(applied.from_shifted_plan));
  figures_.set("applied_from_fallback_plan", static_cast<double>(applied.from_fallback_plan));
  figures_.set("applied_safe_stop", static_cast<double>(applied.safe_stops));
  figures_.set("plans_refused_shape", static_cast<double>(applied.refused_shape));
  figures_.set("plans_refused_out_of_bounds", static_cast<double>(applied.refused_out_of_bounds));
  figures_.set("plans_refused_cycle", static_cast<double>(applied.refused_cycle));
  figures_.set("plans_refused_stamp", static_cast<double>(applied.refused_stamp));
  if (sim_) {
    figures_.set("potential", sim_->totals().potential_shared_per_player);
    figures_.set("max_violation", sim_->totals().max_violation);
  }
  service::report_writer(figures_, states_);
  for (const CarPlanReader& car : plans_) service::report_reader(figures_, car.reader);
  service::report_reader(figures_, echo_);  // world states: foreign/… is a second source
  (void)telemetry_.write(figures_.message(stamp));
}

FollowerCounters PerceptionNode::follower_totals() const {
  FollowerCounters t;
  for (const PlanFollower& f : followers_) t += f.counters();
  return t;
}

int PerceptionNode::run(const service::StopFlag& stop) {
  const int code = config_.source == Source::Simulation ? run_simulation(stop) : run_record(stop);
  report(clock_.stamp_now_ns());
  if (record_) record_->flush();
  if (counters_.foreign_states > 0)
    log_.warn("{} world states of another source were seen on this domain during the run",
              counters_.foreign_states);
  return code;
}

std::vector<std::string> PerceptionNode::episode_humans() const {
  std::vector<std::string> names{config_.human};
  for (const scenario::Behaviour& b : scenario_.behaviours)
    if (scenario_.game.vehicles[static_cast<std::size_t>(b.vehicle)].role ==
            game::VehicleRole::Human &&
        std::find(names.begin(), names.end(), b.name) == names.end())
      names.push_back(b.name);
  return names;
}

int PerceptionNode::run_simulation(const service::StopFlag& stop) {
  const std::vector<std::string> humans = episode_humans();
  const Steady::time_point start = clock_.steady_now();
  const auto elapsed_s = [&] {
    return std::chrono::duration<double>(clock_.steady_now() - start).count();
  };
  std::uint64_t offset = 0;
  int code = kRunCompleted;
  for (int episode = 0;; ++episode) {
    if (episode > 0) {
      const std::string& human = humans[static_cast<std::size_t>(episode) % humans.size()];
      // From the initial state again; one cycle number left out, so that a
      // learner sees a gap and drops the step across the restart.
      offset += static_cast<std::uint64_t>(sim_->step_index()) + 1;
      sim_ = std::make_unique<simulation::TrafficSimulation>(
          scenario_, human,
          simulation::TrafficSimulationOptions{
              .planner = {.solver = solver::with_limit_mode(scenario_.solver, config_.limits)}});
      ++counters_.episodes;
      log_.info("episode {} from cycle {}: human '{}', {:.0f} s so far", episode + 1, offset, human,
                elapsed_s());
    }
    code = run_episode(stop, offset);
    const bool enough =
        config_.episodes > 0 ? episode + 1 >= config_.episodes : elapsed_s() >= config_.duration_s;
    const bool out_of_time = config_.duration_s > 0 && elapsed_s() >= config_.duration_s;
    if (code != kRunCompleted || stop.stop_requested() || enough || out_of_time) break;
  }
  return code;
}

int PerceptionNode::run_episode(const service::StopFlag& stop, std::uint64_t offset) {
  const game::GameDefinition& def = scenario_.game;
  const int steps = this->steps();
  const auto ts = std::chrono::nanoseconds(static_cast<std::int64_t>(def.ts * 1e9));
  if (offset == 0) t0_ = clock_.steady_now();
  Steady::time_point& t0 = t0_;
  std::vector<Eigen::Vector2d> inputs(followers_.size());
  history_.clear();
  history_.reserve(static_cast<std::size_t>(steps));
  while (sim_->step_index() < steps && !stop.stop_requested()) {
    const auto cycle = offset + static_cast<std::uint64_t>(sim_->step_index());
    // Cycle 0 is a handshake in both clocks: it waits until every planner is there
    // and has answered; the realtime ticks start after it.
    const bool lockstep = config_.clock == CycleClock::Lockstep || cycle == 0;
    const Steady::time_point tick = t0 + ts * static_cast<std::int64_t>(cycle);
    if (!lockstep) std::this_thread::sleep_until(tick);
    messages::WorldState world = conversions::to_world_state(
        def, {sim_->states(), sim_->last_inputs()}, cycle, clock_.stamp_now_ns());
    current_cycle_ = cycle;  // the cycle the followers take plans for
    publish(world);
    // What follows the publish has no deadline: it runs on the low-priority
    // thread, so that this one blocks at once and leaves its CPU to the planners.
    recording_ = &world;
    humans_->run(plan_humans_);
    if (lockstep) {
      const auto limit = cycle == 0 ? config_.startup_timeout : config_.lockstep_timeout;
      const Steady::time_point until = clock_.steady_now() + limit;
      Steady::time_point resend = clock_.steady_now() + config_.repeat;
      for (drain(); !all_answered(cycle) && !stop.stop_requested(); drain()) {
        const Steady::time_point now = clock_.steady_now();
        if (now >= until) break;
        if (now >= resend) {
          // Stamped anew: the state is as current as when first sent (nothing
          // moves until every planner answers), and a planner that sees it only
          // now gets its whole deadline.
          world.stamp_ns = clock_.stamp_now_ns();
          publish(world);
          resend = now + config_.repeat;
        }
        std::this_thread::sleep_for(kPoll);
      }
      if (stop.stop_requested()) return kRunStopped;
      if (!all_answered(cycle)) {
        if (cycle == 0) {
          std::string missing;
          for (const PlanFollower& f : followers_)
            if (!f.has_plan_for(0)) missing += " '" + def.vehicles[f.vehicle()].name + "'";
          log_.error(
              "no plan of{} within {} ms of the first world state: is its planner running "
              "on this domain?",
              missing, config_.startup_timeout.count());
          return kStartupTimeout;
        }
        ++counters_.lockstep_timeouts;
        log_.warn(
            "cycle {}: not every planner answered within {} ms: those cars follow their last plans",
            cycle, config_.lockstep_timeout.count());
      }
    } else {
      for (drain(); clock_.steady_now() < tick + ts && !stop.stop_requested(); drain())
        std::this_thread::sleep_for(kPoll);
    }
    if (cycle == 0) t0 = clock_.steady_now() - ts;  // the realtime ticks start now
    for (std::size_t a = 0; a < followers_.size(); ++a)
      inputs[a] = followers_[a].input(cycle, sim_->states()[followers_[a].vehicle()]);
    history_.push_back(sim_->states());
    const simulation::StepMetrics& m = sim_->advance(inputs);
    ++counters_.cycles;
    service::Notifier::instance().cycle(cycle);
    if (cycle % 5 == 0 || m.violation > 1e-2)
      log_.info("cycle {}: potential {:.4f}, violation {:.2e}{}", cycle,
                sim_->totals().potential_shared_per_player, m.violation,
                followers_.empty() || followers_[0].last_source() == car::PlanOutcome::Applied
                    ? ""
                    : ", a car followed a fallback");
    if (cycle % 5 == 4) report(clock_.stamp_now_ns());
  }
  if (record_) {  // the final state, after the last step (not published: nobody plans from it)
    const messages::WorldState final_state = conversions::to_world_state(
        def, {sim_->states(), sim_->last_inputs()},
        offset + static_cast<std::uint64_t>(sim_->step_index()), clock_.stamp_now_ns());
    record_->write({final_state.stamp_ns, "final_state", final_state});
  }
  write_result();
  const simulation::TrafficTotals& t = sim_->totals();
  log_.info("run ended after {} steps: potential {:.4f} (shared once {:.4f}), max violation {:.3e}",
            sim_->step_index(), t.potential_shared_per_player, t.potential_shared_once,
            t.max_violation);
  return stop.stop_requested() && sim_->step_index() < steps ? kRunStopped : kRunCompleted;
}

int PerceptionNode::run_record(const service::StopFlag& stop) {
  records::RecordReader in(config_.record_in);
  std::optional<std::int64_t> first_stamp;
  const Steady::time_point t0 = clock_.steady_now();
  while (std::optional<records::RecordEntry> e = in.next()) {
    drain();
    if (stop.stop_requested()) break;
    auto* world = std::get_if<messages::WorldState>(&e->message);
    if (world == nullptr || e->topic == "final_state") continue;
    if (!first_stamp) first_stamp = world->stamp_ns;
    const auto offset = std::chrono::nanoseconds(static_cast<std::int64_t>(
        static_cast<double>(world->stamp_ns - *first_stamp) / config_.rate));
    std::this_thread::sleep_until(t0 + offset);
    messages::WorldState out = *world;
    out.stamp_ns = clock_.stamp_now_ns();  // stamped when perceived now
    publish(out);
    if (record_) record_->write({out.stamp_ns, states_.topic(), out});
    ++counters_.cycles;
  }
  if (in.error()) {
    log_.error("{}", in.error()->message);
    return 1;
  }
  log_.info("replayed {} world states from {}", counters_.cycles, config_.record_in);
  return kRunCompleted;
}

void PerceptionNode::write_result() const {
  if (result_out_.empty() || !sim_) return;
  std::ofstream out(result_out_);
  const simulation::TrafficTotals& t = sim_->totals();
  char line[256];
  out << "# The result of one closed-loop run (gpgstack-perception-replay)\n";
  out << "scenario: " << scenario_.name << "\nhuman: " << config_.human
      << "\nbelief: " << config_.belief << "\nlearning: " << (config_.learning ? "true" : "false")
      << "\nsteps: " << sim_->step_index() << "\n";
  std::snprintf(line, sizeof line,
                "potential_shared_per_player: %.17g\npotential_shared_once: %.17g\n"
                "max_violation: %.17g\nmin_distance: %.17g\n",
                t.potential_shared_per_player, t.potential_shared_once, t.max_violation,
                t.min_distance);
  out << line;
  const FollowerCounters applied = follower_totals();
  out << "plans_received_fallback: " << applied.fallback_plans
      << "\napplied_from_plan: " << applied.from_plan
      << "\napplied_from_fallback_plan: " << applied.from_fallback_plan
      << "\napplied_from_shifted_plan: " << applied.from_shifted_plan
      << "\napplied_safe_stop: " << applied.safe_stops
      << "\nlockstep_timeouts: " << counters_.lockstep_timeouts << "\n";
  // Did each autonomous car do what it is in the scene for (its goal), as the
  // one-process tools measure it: a run that freezes shows here too.
  const std::vector<simulation::CarProgress> progress =
      simulation::measure_progress(scenario_, sim_->autonomous_vehicles(), history_);
  out << "progress:" << (progress.empty() ? " []\n" : "\n");
  for (const simulation::CarProgress& p : progress) {
    std::snprintf(line, sizeof line,
                  "  - {vehicle: %s, goal: %s, completed: %s, completed_step: %d, distance: %.17g, "
                  "slow_seconds: %.17g}\n",
                  scenario_.game.vehicles[static_cast<std::size_t>(p.vehicle)].name.c_str(),
                  p.has_goal ? "true" : "false", p.completed ? "true" : "false", p.completed_step,
                  p.distance, p.slow_seconds);
    out << line;
  }
  if (!out) log_.error("cannot write the result file {}", result_out_);
}

}  // namespace gpgstack::perception
