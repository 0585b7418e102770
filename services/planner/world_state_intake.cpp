#include "world_state_intake.hpp"

#include "gpgstack/service/notifier.hpp"
#include "gpgstack/service/world_state_order.hpp"
#include "gpgstack/transport/log_rate.hpp"

#include <spdlog/spdlog.h>

#include <stdexcept>
#include <string>

namespace gpgstack::planner {

WorldStateIntake::WorldStateIntake(const game::GameDefinition& def,
                                   std::chrono::milliseconds max_stamp_skew,
                                   const service::Clock& clock, spdlog::logger& log,
                                   PlannerCounters& counters)
    : def_(def), max_stamp_skew_(max_stamp_skew), clock_(clock), log_(log), counters_(counters) {}

WorldStateIntake::Action WorldStateIntake::take(const messages::WorldState& world, car::Car& car,
                                                conversions::GameState& state) {
  const std::int64_t now = clock_.stamp_now_ns();
  const std::int64_t skew = std::chrono::nanoseconds(max_stamp_skew_).count();
  std::string why;
  if (world.stamp_ns > now + skew || world.stamp_ns < now - skew) {
    why = fmt::format("its stamp is {:.3f} s from this clock (limit {} ms)",
                      static_cast<double>(world.stamp_ns - now) * 1e-9, max_stamp_skew_.count());
  } else {
    try {
      conversions::from_world_state(def_, world, state);  // reuses its storage
    } catch (const std::invalid_argument& e) {
      why = e.what();
    }
  }
  if (!why.empty()) {
    if (++counters_.invalid_states; transport::worth_logging(counters_.invalid_states))
      log_.warn("refused world state of cycle {}: {} ({} so far)", world.cycle, why,
                counters_.invalid_states);
    return Action::Refused;
  }
  if (!car.contingency().has_plan() || !last_stamp_ns_) return Action::Answer;
  const std::uint64_t last = car.contingency().plan().cycle;
  if (service::order_of(world.cycle, world.stamp_ns, service::LastState{last, *last_stamp_ns_}) ==
      service::StateOrder::NewRun) {
    // Perception started again from cycle 0: the last plan belongs to the old
    // run, so there is nothing to shift or resend; this state is answered anew.
    ++counters_.new_runs;
    log_.info(
        "world state of cycle {} after cycle {}, stamped later: a new run (perception restarted)",
        world.cycle, last);
    service::Notifier::instance().event("new-run " + std::to_string(world.cycle));
    car.new_run();
    return Action::Answer;
  }
  if (world.cycle == last) {
    ++counters_.repeated_states;
    return Action::Repeated;
  }
  if (world.cycle < last) {
    ++counters_.stale_states;
    return Action::Stale;
  }
  return Action::Answer;
}

void WorldStateIntake::answering(const messages::WorldState& world,
                                 std::chrono::steady_clock::time_point arrival) {
  last_stamp_ns_ = world.stamp_ns;
  last_arrival_ = arrival;
}

bool WorldStateIntake::silent_for(std::chrono::milliseconds timeout) const {
  return last_stamp_ns_ && clock_.steady_now() - last_arrival_ > timeout;
}

}  // namespace gpgstack::planner
